// tvplan — whether every configuration of a box of configurations collides with an obstacle at
// one time (the blocked-cell test of arrival/schedule_bound.h, shared with verify/doomed.h).
//
// The proof (schedule_bound.h's file comment): segments inside the robot's box shapes (the three
// central axes of each box) at the box's centre q_c, and the obstacles' boxes. Moving from q_c to
// any q of the box moves each point of link l by at most m_l (the link-chain bound). A segment
// that crosses an obstacle box in one of its axes by more than m_l on each side meets the box
// after any such move (intermediate value theorem), so the link meets the obstacle.
#pragma once

#include <array>
#include <optional>
#include <utility>
#include <vector>

#include "kinematics/kinematics.h"
#include "model/model.h"

namespace tvplan::blocked {

/// A segment c + s·u, s ∈ [−1, 1], in the world [m].
struct Segment {
  Eigen::Vector3d c, u;
};

/// An obstacle box at one time: centre, axes (columns of R) and half extents [m].
struct PlacedBox {
  Eigen::Matrix3d R;
  Eigen::Vector3d c, e;
};

/// The robot's box shapes as link frame boxes, and per link the displacement bound m_l [m] for a
/// move from a box of configurations' centre to any configuration of it (kInfinity: the link is
/// left out).
struct LinkBoxes {
  std::vector<std::pair<int, Pose>> boxes;  ///< (link, X_LS · half-extent scale): the box's three half axes as columns
  std::vector<double> margin;               ///< per link
};

/// The link boxes and their margins for configurations within ±half_width [rad | m] of a centre.
LinkBoxes link_boxes(const RobotModel& robot, const Eigen::VectorXd& half_width);

/// The three central axes of each of `boxes` at the configuration `kin` was computed for
/// (forward_kinematics), one array per box, appended to `out`.
void box_segments(const KinematicsData& kin, const LinkBoxes& boxes, std::vector<std::array<Segment, 3>>& out);

/// The obstacles' box shapes placed at time t [s], each with its obstacle's index.
void obstacle_boxes_at(const Scene& scene, double t, std::vector<std::pair<int, PlacedBox>>& out);

/// A (link, obstacle) pair every configuration of the box meets.
struct BlockingPair {
  int link = -1, obstacle = -1;
};

/// The first (link, obstacle) pair, not excluded by the robot, that proves every configuration
/// of the box collides with an obstacle box placed in `obstacles`: `segments` are the box's
/// centre's (box_segments, one array per entry of boxes.boxes). nullopt: no proof (the box may
/// still be blocked).
std::optional<BlockingPair> blocking_pair(const RobotModel& robot, const LinkBoxes& boxes, const std::array<Segment, 3>* segments,
                                          const std::vector<std::pair<int, PlacedBox>>& obstacles);

}  // namespace tvplan::blocked
