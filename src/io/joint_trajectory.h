// tvplan io — a sampled trajectory as ROS's trajectory_msgs/JointTrajectory, in JSON.
//
// The message's fields (ROS 2 names): header {stamp {sec, nanosec}, frame_id}, joint_names,
// points [{positions, velocities, accelerations, effort, time_from_start {sec, nanosec}}].
// One point per CSV row, one entry per joint (RobotModel::joints order, dependent joints
// included, as the CSV): θ_j = a·q + b and its rates a·q̇, a·q̈ [rad | m, /s, /s²], efforts
// [N·m | N] (an empty list when the trajectory has none). header.stamp is the first sample's
// time t₀ in the scene's clock; time_from_start is t − t₀, rounded to the nanosecond.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "model/model.h"
#include "trajectory/trajectory.h"

namespace tvplan {

/// Writes `trajectory` of `robot` as one JSON object (the message above), indented.
void write_joint_trajectory_json(std::ostream& out, const RobotModel& robot, const SampledTrajectory& trajectory);

/// The message as read back (for tests and for tools that check a file).
struct JointTrajectoryMessage {
  struct Duration {
    std::int64_t sec = 0;        ///< [s]
    std::uint32_t nanosec = 0;   ///< [ns], < 10⁹
    double seconds() const { return static_cast<double>(sec) + nanosec * 1e-9; }
  };
  struct Point {
    std::vector<double> positions, velocities, accelerations, effort;
    Duration time_from_start;
  };
  Duration stamp;
  std::string frame_id;
  std::vector<std::string> joint_names;
  std::vector<Point> points;
};

/// Parses a message written by write_joint_trajectory_json (or any JSON of that shape). Throws
/// InputError naming `path` on malformed JSON, a missing or mistyped field, or a point whose
/// lists do not match joint_names in length.
JointTrajectoryMessage read_joint_trajectory_json(const std::string& text, const std::string& path);

}  // namespace tvplan
