#include "io/joint_trajectory.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <ostream>

#include "model/error.h"

namespace tvplan {
namespace {

// ordered_json keeps the message's field order (header, joint_names, points; positions … time_from_start).
using json = nlohmann::ordered_json;

/// A time [s] as ROS's builtin_interfaces/Duration (sec, nanosec ∈ [0, 10⁹)).
json duration(double seconds) {
  const long long ns = std::llround(seconds * 1e9);
  long long sec = ns / 1000000000LL, nanosec = ns % 1000000000LL;
  if (nanosec < 0) nanosec += 1000000000LL, sec -= 1;
  return json{{"sec", sec}, {"nanosec", nanosec}};
}

}  // namespace

void write_joint_trajectory_json(std::ostream& out, const RobotModel& robot, const SampledTrajectory& trajectory) {
  json names = json::array();
  for (const Joint& j : robot.joints) names.push_back(j.name);
  const double t0 = trajectory.t.empty() ? 0 : trajectory.t.front();
  json points = json::array();
  for (std::size_t i = 0; i < trajectory.t.size(); ++i) {
    const TrajectoryState& s = trajectory.states[i];
    json positions = json::array(), velocities = json::array(), accelerations = json::array(), effort = json::array();
    for (const Joint& j : robot.joints) {
      positions.push_back(j.dep_a * s.q[j.dof] + j.dep_b);
      velocities.push_back(j.dep_a * s.qd[j.dof]);
      accelerations.push_back(j.dep_a * s.qdd[j.dof]);
    }
    if (i < trajectory.effort.size())
      for (Eigen::Index k = 0; k < trajectory.effort[i].size(); ++k) effort.push_back(trajectory.effort[i][k]);
    points.push_back({{"positions", positions},
                      {"velocities", velocities},
                      {"accelerations", accelerations},
                      {"effort", effort},
                      {"time_from_start", duration(trajectory.t[i] - t0)}});
  }
  const json message = {{"header", {{"stamp", duration(t0)}, {"frame_id", "world"}}}, {"joint_names", names}, {"points", points}};
  out << message.dump(1) << '\n';
}

JointTrajectoryMessage read_joint_trajectory_json(const std::string& text, const std::string& path) {
  json message;
  try {
    message = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(path, 0, std::string("malformed JSON: ") + e.what());
  }
  JointTrajectoryMessage m;
  try {
    auto read_duration = [](const json& d) {
      JointTrajectoryMessage::Duration out;
      out.sec = d.at("sec").get<std::int64_t>();
      out.nanosec = d.at("nanosec").get<std::uint32_t>();
      return out;
    };
    m.stamp = read_duration(message.at("header").at("stamp"));
    m.frame_id = message.at("header").at("frame_id").get<std::string>();
    m.joint_names = message.at("joint_names").get<std::vector<std::string>>();
    const std::size_t n = m.joint_names.size();
    for (const json& p : message.at("points")) {
      JointTrajectoryMessage::Point point;
      point.positions = p.at("positions").get<std::vector<double>>();
      point.velocities = p.at("velocities").get<std::vector<double>>();
      point.accelerations = p.at("accelerations").get<std::vector<double>>();
      point.effort = p.at("effort").get<std::vector<double>>();
      point.time_from_start = read_duration(p.at("time_from_start"));
      for (const auto* list : {&point.positions, &point.velocities, &point.accelerations})
        if (list->size() != n)
          throw InputError(path, 0, "point " + std::to_string(m.points.size()) + " has " + std::to_string(list->size()) +
                                        " values for " + std::to_string(n) + " joints");
      if (!point.effort.empty() && point.effort.size() != n)
        throw InputError(path, 0, "point " + std::to_string(m.points.size()) + " has " + std::to_string(point.effort.size()) + " efforts");
      m.points.push_back(std::move(point));
    }
  } catch (const json::exception& e) {
    throw InputError(path, 0, std::string("not a JointTrajectory: ") + e.what());
  }
  return m;
}

}  // namespace tvplan
