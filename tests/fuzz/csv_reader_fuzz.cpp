// libFuzzer harness: the trajectory and base-point CSV readers on arbitrary bytes, for a robot
// with a dependent joint (the columns of a follower must agree with its dimension). The first
// byte chooses the reader; the rest is the file, written to a temporary file per process.
// Every input must read or raise InputError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "io/io.h"

namespace {

const char* const kRobot = R"(<scene>
  <robot name="arm">
    <link name="base"/>
    <link name="upper"><box size="0.5 0.05 0.05" xyz="0.25 0 0"/><inertial density="1000"/></link>
    <link name="left"><box size="0.02 0.02 0.1"/><inertial density="1000"/></link>
    <link name="right"><box size="0.02 0.02 0.1"/><inertial density="1000"/></link>
    <joint name="shoulder" type="revolute" parent="base" child="upper"><limit lower="-3" upper="3" effort="50"/></joint>
    <joint name="left_jaw" type="prismatic" parent="upper" child="left"><limit lower="0" upper="0.05" effort="10"/></joint>
    <joint name="right_jaw" type="prismatic" parent="upper" child="right"><limit lower="-0.05" upper="0" effort="10"/>
      <follows joint="left_jaw" factor="-1"/></joint>
  </robot>
  <task name="move"><start t="0" q="0 0"/><goal t="1" q="1 0.05"/></task>
</scene>)";

const tvplan::RobotModel& robot() {
  static const tvplan::RobotModel r = tvplan::parse_scene(kRobot, "robot.xml").robots[0];
  return r;
}

const std::string& temporary() {
  static const std::string path = "/tmp/tvplan-csv-fuzz-" + std::to_string(::getpid()) + ".csv";
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  {
    std::ofstream out(temporary(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    if (data[0] & 1)
      tvplan::read_basepoints_csv(temporary(), robot());
    else
      tvplan::read_trajectory_csv(temporary(), robot());
  } catch (const tvplan::InputError&) {
  }
  return 0;
}
