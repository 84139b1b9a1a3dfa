// tvplan — building and checking a model (used by io/ and by tests that build models in code).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "model/model.h"

namespace tvplan {

/// Completes a robot whose links, joints and dofs are filled in: checks that links and joints
/// form a tree rooted at link 0 (one parent each, no cycle, known parents), that limits are
/// ordered and efforts non-negative, computes Topology (section 4.1: Boolean topology matrix,
/// transitive closure, modified closure for dependent joints), the Dof limits implied by
/// dependent joints, and adds adjacent link pairs to self_collision_excluded.
/// Throws InputError naming `file` and the offending element's source_line.
void finalize_robot(RobotModel& robot, const std::string& file = "");

/// What is wrong with a robot's tree of links and joints (Def. 4.1: a rooted directed tree, link
/// 0 the base), as link_tree finds it. Faults of joints come in joint index order, each joint's
/// in the order of the kinds below; then links without a parent; then cycles.
struct TreeFault {
  enum class Kind {
    NoLinks,       ///< the robot has no link at all
    UnknownParent, ///< `joint`'s parent_link is no link index
    UnknownChild,  ///< `joint`'s child_link is no link index
    SelfLoop,      ///< `joint` connects `link` to itself
    BaseAsChild,   ///< `joint` has the base (`link` = 0) as its child
    TwoParents,    ///< `link` is the child of `first_parent` and of `joint`, a later joint
    NoParent,      ///< `link`, not the base, is the child of no joint
    Cycle,         ///< following parents from `link` (whose parent joint is `joint`) never reaches the base
  };
  Kind kind = Kind::NoLinks;
  int joint = -1;         ///< index into RobotModel::joints, or -1
  int link = -1;          ///< index into RobotModel::links, or -1
  int first_parent = -1;  ///< TwoParents: the joint that has `link` as its child first
  std::vector<int> path;  ///< Cycle: the links met following parents from `link`, each once
};

/// Links the tree: sets every link's parent_joint and child_joints and topology.joint_order
/// (breadth-first from the base, parents before children) from the joints' parent_link and
/// child_link. Returns the first fault, or nothing if the robot is a tree rooted at link 0.
/// finalize_robot calls it; io/ calls it earlier to word a fault in the scene's terms.
std::optional<TreeFault> link_tree(RobotModel& robot);

/// The InputError finalize_robot raises for a tree fault (file, the offending element's line).
InputError tree_error(const RobotModel& robot, const TreeFault& fault, const std::string& file);

/// A configuration dimension that no value keeps within the limits of all joints following it.
struct DofLimitFault {
  int dof = -1;    ///< index into RobotModel::dofs
  int joint = -1;  ///< the joint (in index order) whose limits left `dof` no valid value
};

/// Def. 4.6: narrows every dimension's limits to the values x with lower ≤ a·x + b ≤ upper for
/// every joint following it (each an interval, so their intersection is one too), and its speed
/// and acceleration bounds likewise, f_j being linear. Needs every joint's dof and dependency.
/// Returns the first dimension left empty (dimensions, then joints, in index order), or nothing.
/// Calling it again changes nothing; finalize_robot calls it, and io/ earlier for its messages.
std::optional<DofLimitFault> intersect_dof_limits(RobotModel& robot);

/// Fixed origin of a joint from modified (Craig) Denavit–Hartenberg parameters of the link
/// before it: X_PJ = Rot_x(alpha)·Trans_x(a)·Trans_z(d)·Rot_z(theta_offset). Craig's form is
/// the one whose joint motion is a rotation about / translation along the local z axis after
/// a fixed transform, which is how tvplan moves joints. [m, rad]
Pose dh_origin(double a, double alpha, double d, double theta_offset);

/// Tessellated primitives, centred at the shape frame origin (cylinder axis = z).
/// `segments` is the number of facets around a circle. The mesh circumscribes the primitive
/// (every face plane is at least the radius from the axis or centre), so a mesh proven free
/// proves the primitive free; it reaches out by at most radius·(1/cos(π/segments) − 1) for a
/// cylinder and about twice that for a sphere (1.96 % and 3.88 % of the radius at 16 segments).
constexpr int kDefaultSegments = 16;
TriangleMesh tessellate_box(const Eigen::Vector3d& size);
TriangleMesh tessellate_cylinder(double radius, double length, int segments = kDefaultSegments);
TriangleMesh tessellate_sphere(double radius, int segments = kDefaultSegments);

/// Mass properties of a shape of uniform density [kg/m³], in the shape's own frame: in closed
/// form for the primitives (the solid the scene declares, not its tessellation), by
/// mesh_mass_properties for meshes.
MassProperties shape_mass_properties(const Shape& shape, double density);

/// Mass properties of a closed, consistently oriented triangle mesh of uniform density
/// [kg/m³] by the polyhedral mass-properties algorithm of Mirtich (1996). Inertia about the
/// centre of mass. Throws InputError if the mesh encloses no positive volume.
MassProperties mesh_mass_properties(const TriangleMesh& mesh, double density);

/// Combines bodies given in one frame (parallel-axis theorem). `X_FB[i]` is the pose of body i.
MassProperties combine_mass_properties(const std::vector<MassProperties>& bodies, const std::vector<Pose>& X_FB);

/// Motions of obstacles (section 4.2).
std::shared_ptr<const ObstacleMotion> make_static_motion(const Pose& X_WO);

/// Pose coordinates (x, y, z, yaw, pitch, roll) as muparser formulas of `t` [s]. Results are
/// multiplied by length_unit (x, y, z) and angle_unit (angles) to give SI values. With
/// period > 0 the motion repeats: o(t) = o(t0 + fmod(t - t0, period)) with t0 = 0.
/// Throws InputError (file, line) if a formula does not parse or uses names other than t,
/// pi and muparser's built-in functions.
std::shared_ptr<const ObstacleMotion> make_formula_motion(const std::array<std::string, 6>& formulas,
                                                          double length_unit, double angle_unit, double period,
                                                          const std::string& file, int line);

/// A moving goal (issue 17): configuration dimension d at time t is formulas[d] (muparser, of t
/// [s], with tvplan's formula functions) times units[d] (to rad or m). The velocity is the
/// central difference of the formula over ±10⁻⁶ s (exact up to rounding for polynomials of
/// degree ≤ 2). Throws InputError (file, line) if a formula does not parse or uses another name.
std::shared_ptr<const GoalMotion> make_goal_formula_motion(const std::vector<std::string>& formulas,
                                                           const std::vector<double>& units, const std::string& file,
                                                           int line);

struct Keyframe {
  double t = 0;               ///< [s], strictly increasing
  PoseCoordinates pose;       ///< SI
};
/// Piecewise-linear interpolation of pose coordinates between keyframes, held constant before
/// the first and after the last (or repeating with the given period > 0).
std::shared_ptr<const ObstacleMotion> make_keyframe_motion(std::vector<Keyframe> keyframes, double period);
/// The exact σ of a keyframe motion: the largest translational and angular speed over its pieces.
MaxSpeed keyframe_max_speed(const std::vector<Keyframe>& keyframes);

/// The largest speed of a motion seen by sampling [t0, t1] with `samples` intervals (used to
/// reject a declared σ that a formula exceeds). Angular speed is that of the rotation.
MaxSpeed sampled_max_speed(const ObstacleMotion& motion, double t0, double t1, int samples);

}  // namespace tvplan
