// Scenes for tests made from a scene file with a few edits, and the 1-dof arm's inertia
// (tests of the lower bounds: torque_bound_test.cpp, path_bound_test.cpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "dynamics/dynamics.h"
#include "io/io.h"
#include "test_files.h"

namespace tvplan::test {

/// The scene file `file` (relative to the source folder) with each `from` replaced by `to` (each once).
inline Scene edited_scene(const std::string& file, const std::vector<std::pair<std::string, std::string>>& edits) {
  const std::string path = std::string(TVPLAN_SOURCE_DIR) + "/" + file;
  std::string xml = slurp(path);
  for (const auto& [from, to] : edits) xml.replace(xml.find(from), from.size(), to);
  return parse_scene(xml, path);
}

/// The joint-space inertia of a 1-dof robot without gravity (τ at q̈ = 1, at rest).
inline double inertia_of(const RobotModel& robot) {
  DynamicsData dyn = make_dynamics_data(robot);
  inverse_dynamics(robot, dyn, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1), Eigen::Vector3d::Zero());
  return dyn.tau[0];
}

}  // namespace tvplan::test
