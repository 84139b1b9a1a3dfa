#include <gtest/gtest.h>

#include "model/model.h"

namespace tvplan {
TEST(Model, PoseCoordinatesYawPitchRoll) {
  PoseCoordinates c;
  c.x = 1; c.yaw = M_PI / 2;
  Pose X = to_pose(c);
  EXPECT_NEAR((X * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(1, 1, 0)).norm(), 0, 1e-12);
}
}  // namespace tvplan
