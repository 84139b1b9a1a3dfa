// tvplan io — robots from URDF files (urdfdom), mapped onto the link tree of section 4.1.
//
// The mapping (schemas/FORMAT.md, "Robots from URDF"): revolute and prismatic joints with their
// limits; continuous joints as revolute without position limits; fixed joints merged into their
// parent link (shapes and inertia combined); an axis other than +z folded into the joint's fixed
// origin (the child link frame turns with it); mimic joints as dependent joints f(x) = a·x + b;
// the inertial origin and tensor; collision geometry (never visual) as boxes, cylinders, spheres
// and meshes with their scale. Floating and planar joints are refused. URDF is in metres and
// radians whatever the scene's <units>.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "model/model.h"

namespace tvplan::io_detail {

/// Where `package://NAME/…` resolves: the scene's <package name="NAME" path="…"/> first, then
/// the folders of ROS_PACKAGE_PATH (as ROS does: a folder FOLDER/NAME, or a folder itself
/// named NAME).
struct PackagePaths {
  std::map<std::string, std::string> scene;  ///< NAME → folder (already resolved from the scene file)
  std::vector<std::string> ros_package_path; ///< the environment's folders, in their order
};

/// The folders of a ROS_PACKAGE_PATH value (':'-separated; empty pieces dropped).
std::vector<std::string> split_ros_package_path(const char* value);

/// A URDF robot in tvplan's terms. `robot` has links, joints and dofs filled in but is not
/// finalised (finalize_robot), so that the scene can still override limits and add exclusions.
struct UrdfRobot {
  RobotModel robot;
  /// Every URDF link (also those merged away by fixed joints): the tvplan link it became and
  /// X_LU, the pose of the URDF link frame in that link's frame (an axis other than +z turns
  /// the tvplan frame; a fixed joint offsets a merged link).
  struct LinkPlace {
    int link = -1;
    Pose X_LU = Pose::Identity();
  };
  std::map<std::string, LinkPlace> links;
  /// Every movable URDF joint's index in robot.joints.
  std::map<std::string, int> joints;
  /// Line of each URDF link and joint element by name, for messages about the URDF file.
  std::map<std::string, int> link_lines, joint_lines;
};

/// Reads the URDF file at `path` (already resolved). Every problem raises InputError naming the
/// URDF file and the line of the offending element (or, for what urdfdom rejects without saying
/// where, the element it names). Meshes are read with assimp; each URDF mesh, visual or
/// collision, must resolve and read (a visual mesh that is missing is a broken description),
/// but only collision geometry becomes shapes.
UrdfRobot read_urdf_robot(const std::string& path, const PackagePaths& packages);

/// The disabled collision pairs of an SRDF file (<disable_collisions link1="…" link2="…"/>),
/// as tvplan link index pairs (a < b) through `urdf.links`; pairs inside one merged link are
/// dropped. Throws InputError (SRDF file:line) for an unknown link or malformed XML.
std::vector<std::pair<int, int>> read_srdf_disabled_pairs(const std::string& path, const UrdfRobot& urdf);

}  // namespace tvplan::io_detail
