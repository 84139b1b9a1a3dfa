// tvplan — building and checking a model (used by io/ and by tests that build models in code).
#pragma once

#include <array>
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
