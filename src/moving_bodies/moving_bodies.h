// tvplan — bodies whose motion comes from code, for the collision world (section 4.2).
//
// A collision world (collision/collision.h) takes, besides the scene's obstacles, moving bodies:
// Obstacles whose pose X_WO(t) is an ObstacleMotion implemented in C++ and whose σ bounds that
// motion. The main use is decoupled (prioritised) planning of several robots: a robot planned
// after another treats the other's links, following its planned trajectory, as moving
// obstacles. This component turns a robot and a trajectory (or a configuration) into such
// bodies; the collision code treats them like any obstacle that moves by formula.
//
// Why σ is sound (robot_as_moving_bodies). Link L hangs from the base by the chain of joints
// i = 1 … m; joint i moves about (revolute) or along (prismatic) the z axis z_i of its frame
// J_i at the rate θ̇_i = a_i·q̇_d(i) (Def. 4.6). The velocity of L's frame origin p_L and its
// angular velocity are exactly (the geometric Jacobian of a serial chain)
//   v_L = Σ_revolute θ̇_i·z_i × (p_L − p_Ji) + Σ_prismatic θ̇_i·z_i,   ω_L = Σ_revolute θ̇_i·z_i,
// so |v_L| ≤ Σ_revolute |a_i|·Q̇_i·R_i + Σ_prismatic |a_i|·Q̇_i and |ω_L| ≤ Σ_revolute |a_i|·Q̇_i,
// with Q̇_i the largest |q̇| of dimension d(i) over every section (Trajectory::section_max_speed,
// conservative) and R_i a bound on |p_L − p_Ji| for every configuration of the trajectory: the
// sum over the joints j after i on the chain of |offset of j| (X_PJ's translation) plus, for a
// prismatic joint, the largest |θ_j| over the trajectory's section bounds (as in the link-chain
// bound of section 7.3, with the link frame origin in place of the link's vertices). Before its
// start and after its end the trajectory rests, so the bounds hold for all t.
#pragma once

#include <memory>
#include <vector>

#include "model/model.h"
#include "trajectory/trajectory.h"

namespace tvplan {

/// σ of link `link` of `robot` following `trajectory` (see the header comment): bounds on the
/// speed of the link frame's origin [m/s] and on its angular speed [rad/s] over all t. Zero for
/// the base link. Throws InputError if the trajectory does not fit the robot.
MaxSpeed link_max_speed(const RobotModel& robot, int link, const Trajectory& trajectory);

/// The links of robot `robot` of `scene` following `trajectory` (a trajectory of that robot's
/// configuration dimensions), one body per link in link order: the link's shapes, pose X_WL(t)
/// from forward kinematics of the trajectory at t (at its start configuration before its start
/// time, at its end configuration after its end time), σ from link_max_speed. Bodies named
/// "<robot>.<link>"; a link that does not move (σ = 0) is static.
std::vector<Obstacle> robot_as_moving_bodies(const Scene& scene, int robot, std::shared_ptr<const Trajectory> trajectory);

/// Bounds like σ but over [t0, t1] only: for the motion of a body of robot_as_moving_bodies,
/// link_max_speed's bound from the sections of its trajectory that [t0, t1] meets, per dimension
/// no more than |q̇| at the middle of that time plus max |q̈| of those sections times half its
/// length (section_max_acceleration, never below the true maximum), and zero while it rests
/// before its trajectory's start or after its end; for any other motion `sigma`. For margins
/// that need not cover the whole motion (the space-time A*'s, initial_path.h): a robot waiting
/// for another gets almost none.
MaxSpeed max_speed_within(const ObstacleMotion& motion, const MaxSpeed& sigma, double t0, double t1);

/// The links of robot `robot` of `scene` standing still at configuration q: static bodies
/// (σ = 0) at the poses of forward kinematics, named as by robot_as_moving_bodies.
std::vector<Obstacle> robot_at_rest_bodies(const Scene& scene, int robot, const Eigen::VectorXd& q);

}  // namespace tvplan
