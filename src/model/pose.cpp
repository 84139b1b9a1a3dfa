#include "model/model.h"

namespace tvplan {

// Section 4.2: o_i(t) = (x, y, z, yaw, pitch, roll); R = Rz(yaw)·Ry(pitch)·Rx(roll).
Pose to_pose(const PoseCoordinates& c) {
  Pose X = Pose::Identity();
  X.linear() = (Eigen::AngleAxisd(c.yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(c.pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(c.roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(c.x, c.y, c.z);
  return X;
}

}  // namespace tvplan
