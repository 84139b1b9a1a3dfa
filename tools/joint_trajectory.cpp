// joint_trajectory — a tvplan trajectory CSV as a ROS trajectory_msgs/JointTrajectory in JSON
// (src/io/joint_trajectory.h), for ROS users: `joint_trajectory SCENE TRAJ.csv [-o OUT.json]`.
// The scene names the robot (--robot NAME when it has several) whose joints the CSV holds.
// Exit status 0, or 2 with one `file:line: problem` line for bad input.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>

#include "io/io.h"
#include "io/joint_trajectory.h"

int main(int argc, char** argv) {
  CLI::App app{"A tvplan trajectory CSV as trajectory_msgs/JointTrajectory (JSON)"};
  std::string scene_path, csv_path, out_path, robot_name;
  app.add_option("scene", scene_path, "scene file")->required();
  app.add_option("trajectory", csv_path, "trajectory CSV written by tvplan plan")->required();
  app.add_option("-o,--output", out_path, "JSON file to write (default: standard output)");
  app.add_option("--robot", robot_name, "the robot of a scene with several");
  CLI11_PARSE(app, argc, argv);
  try {
    const tvplan::Scene scene = tvplan::load_scene(scene_path);
    const auto robot = std::find_if(scene.robots.begin(), scene.robots.end(), [&](const tvplan::RobotModel& r) {
      return robot_name.empty() ? true : r.name == robot_name;
    });
    if (robot == scene.robots.end()) throw tvplan::InputError(scene_path, 0, "no robot named '" + robot_name + "'");
    if (robot_name.empty() && scene.robots.size() > 1) throw tvplan::InputError(scene_path, 0, "the scene has several robots: give --robot");
    const tvplan::SampledTrajectory trajectory = tvplan::read_trajectory_csv(csv_path, *robot);
    if (out_path.empty()) {
      tvplan::write_joint_trajectory_json(std::cout, *robot, trajectory);
    } else {
      tvplan::write_file_atomically(out_path, [&](std::ostream& out) { tvplan::write_joint_trajectory_json(out, *robot, trajectory); });
    }
  } catch (const tvplan::InputError& e) {
    std::cerr << "joint_trajectory: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
