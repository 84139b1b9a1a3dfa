#include <cmath>

#include "model/model.h"

namespace tvplan {

namespace {
bool is_positive_zero(double a) { return a == 0 && !std::signbit(a); }
}  // namespace

// Section 4.2: o_i(t) = (x, y, z, yaw, pitch, roll); R = Rz(yaw)·Ry(pitch)·Rx(roll).
Pose to_pose(const PoseCoordinates& c) {
  Pose X = Pose::Identity();
  // An obstacle that only translates (all three angles +0, the usual formula motion) keeps the
  // identity: the product of the three rotations by +0 is exactly the identity matrix (tested),
  // so this only skips computing it at every pose.
  if (!is_positive_zero(c.yaw) || !is_positive_zero(c.pitch) || !is_positive_zero(c.roll))
    X.linear() = (Eigen::AngleAxisd(c.yaw, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(c.pitch, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(c.roll, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  X.translation() = Eigen::Vector3d(c.x, c.y, c.z);
  return X;
}

}  // namespace tvplan
