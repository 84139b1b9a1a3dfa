// tvplan — the immutable description of a planning problem (dissertation ch. 4).
//
// Everything here is built once (by io/ from a scene file, or by tests in code) and never
// changes while planning. Per-query scratch data (link poses, collision objects, dynamics
// buffers) lives with the algorithms that need it: see kinematics/, collision/, dynamics/.
//
// Units: SI and radians everywhere (members say so in brackets). Frames follow FCL's
// monogram notation: X_AB is the pose of frame B measured in frame A; W is the world.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/error.h"

namespace mu {
class ParserBase;
}

namespace tvplan {

/// Defines the functions tvplan adds to muparser's for obstacle formulas (pure, so muparser may
/// fold them into constants):
///   mod(x, y)         floored modulo x − y·floor(x/y): in [0, y) for y > 0, e.g. mod(−1, 3) = 2
///   floor(x), ceil(x) the integers below and above x
///   clamp(x, lo, hi)  min(max(x, lo), hi)
///   step(x)           0 for x < 0, 1 for x ≥ 0 (Heaviside)
void define_formula_functions(mu::ParserBase& parser);

using Pose = Eigen::Isometry3d;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// A triangle mesh in some local frame [m]. Primitives are tessellated into one of these
/// when the scene is built, so collision, rendering and mass properties see one geometry.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  ///< [m]
  std::vector<Eigen::Vector3i> triangles; ///< indices into vertices, counter-clockwise seen from outside
};

/// One shape of a link or obstacle. The primitive parameters are kept for documentation,
/// rendering and closed-form checks; `mesh` is the geometry every algorithm uses.
struct Shape {
  enum class Kind { Box, Cylinder, Sphere, Mesh };
  Kind kind = Kind::Box;
  Pose X_FS = Pose::Identity();      ///< pose of the shape in its link/obstacle frame F
  Eigen::Vector3d box_size{0, 0, 0}; ///< Box: full edge lengths along x, y, z [m]
  double radius = 0;                 ///< Cylinder (axis = local z) and Sphere [m]
  double length = 0;                 ///< Cylinder: full length along local z [m]
  std::string mesh_file;             ///< Mesh: resolved path of the source file
  double mesh_scale = 1;             ///< Mesh: factor applied to the file's vertices (to metres)
  TriangleMesh mesh;                 ///< the geometry, in the shape frame S
  int source_line = 0;               ///< line of the scene file that declared it (for messages)
};

/// Mass properties of a rigid body, expressed in the body's frame.
struct MassProperties {
  double mass = 0;                                        ///< [kg]
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero(); ///< [m], in the body frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      ///< [kg·m²], about the centre of mass, body axes
};

/// The kinds of joint (section 4.1). Code that depends on the kind goes through the functions
/// below or switches over every kind with no `default:` (the build has -Wswitch-enum), so a new
/// kind is a compile error wherever it matters.
enum class JointType { Revolute, Prismatic };

/// Every kind, in the order the scene schema lists them.
inline constexpr JointType kJointTypes[] = {JointType::Revolute, JointType::Prismatic};

/// The scene file's word for the kind: "revolute", "prismatic".
constexpr const char* to_string(JointType type) {
  switch (type) {
    case JointType::Revolute: return "revolute";
    case JointType::Prismatic: return "prismatic";
  }
  return "";
}

/// True if the joint value is an angle [rad] (revolute), false if a length [m] (prismatic).
constexpr bool is_rotational(JointType type) {
  switch (type) {
    case JointType::Revolute: return true;
    case JointType::Prismatic: return false;
  }
  return false;
}

/// The SI unit of the effort a joint exerts: a torque "N·m" (revolute) or a force "N" (prismatic).
constexpr const char* effort_unit_name(JointType type) {
  switch (type) {
    case JointType::Revolute: return "N\u00b7m";
    case JointType::Prismatic: return "N";
  }
  return "";
}

/// A joint connects a parent link to a child link. Its motion is about (revolute) or
/// along (prismatic) the local z axis of the joint frame, after the fixed origin transform
/// X_PJ (section 4.1, "joint frames"). The child link's frame is the moved joint frame.
///
/// Dependencies (Def. 4.6): the joint value is f_j(x) = a·x + b of configuration dimension
/// `dof` (d(j) in the text). An independent joint has a = 1, b = 0 and is the primary joint
/// of its dimension; several joints may share one dimension (gripper jaws, helicoidal joint).
struct Joint {
  std::string name;
  JointType type = JointType::Revolute;
  int parent_link = -1;            ///< index into RobotModel::links
  int child_link = -1;             ///< index into RobotModel::links
  Pose X_PJ = Pose::Identity();    ///< fixed origin: joint frame J in the parent link frame P (at joint value 0)
  double lower = -kInfinity;       ///< joint value limits [rad | m]
  double upper = kInfinity;
  double max_effort = kInfinity;   ///< θ_j: maximum torque [N·m] or force [N]
  double max_velocity = kInfinity; ///< [rad/s | m/s]
  double max_acceleration = kInfinity; ///< [rad/s² | m/s²]
  int dof = -1;                    ///< configuration dimension d(j) this joint follows
  double dep_a = 1;                ///< f_j(x) = dep_a·x + dep_b
  double dep_b = 0;                ///< [rad | m]
  int source_line = 0;
};

/// A rigid link. Links form a tree rooted at link 0 (the robot base, fixed at X_WB).
struct Link {
  std::string name;
  int parent_joint = -1;           ///< joint whose child this link is; -1 for the base link
  std::vector<int> child_joints;   ///< joints whose parent this link is
  std::vector<Shape> shapes;       ///< geometry in the link frame
  MassProperties mass;             ///< in the link frame
  Eigen::Vector3d collision_centre = Eigen::Vector3d::Zero(); ///< [m], link frame (ch. 7; default: joint origin)
  int source_line = 0;
};

/// One configuration-space dimension (a "degree of freedom" of the planner).
struct Dof {
  std::string name;                ///< the name of its primary joint
  int primary_joint = -1;
  double lower = -kInfinity;       ///< limits of the dimension, implied by all joints following it [rad | m | unit of x]
  double upper = kInfinity;
  double max_velocity = kInfinity; ///< per unit of x
  double max_acceleration = kInfinity;
};

/// The topology of section 4.1 as Boolean matrices over joints, closed transitively.
/// previous(i, j) is true when joint j lies on the path from the base to joint i (j ≠ i);
/// next(i, j) = previous(j, i). The "modified closure" for dependent joints relates
/// configuration dimensions: dof_previous(k, l) is true when some joint of dimension l
/// moves a joint of dimension k.
struct Topology {
  std::vector<std::vector<bool>> previous;     ///< [joint][joint]
  std::vector<std::vector<bool>> next;         ///< [joint][joint]
  std::vector<std::vector<bool>> dof_previous; ///< [dof][dof]
  std::vector<int> joint_order;                ///< joints ordered base → tips (parents before children)
  std::vector<int> dof_order_bottom_up;        ///< configuration dimensions ordered base → tips
};

/// A planar mobile base (issue 16): configuration dimensions x, y [m] that translate the robot
/// along two orthogonal horizontal world directions, optionally a heading [rad] about the
/// vertical, with bounds on the norms of the planar velocity and acceleration (seed 002's S+, A+).
/// The per-dimension limits of x and y are at least these (a norm bound implies them).
struct PlanarBase {
  int dof_x = -1, dof_y = -1;
  int dof_heading = -1;                ///< -1: no heading dimension
  double max_speed = kInfinity;        ///< |(ẋ, ẏ)| [m/s]
  double max_acceleration = kInfinity; ///< |(ẍ, ÿ)| [m/s²]
  double max_turn_rate = kInfinity;    ///< |θ̇| [rad/s]
  int source_line = 0;
  /// A differential drive (issue 16): two driven wheels on an axle through the base point, so
  /// the base moves only along its heading (no lateral velocity: −ẋ·sin θ + ẏ·cos θ = 0) and
  /// turns by driving its wheels apart. Wheel ground speeds v ± θ̇·b/2 are bounded.
  struct DifferentialDrive {
    double wheel_separation = 0;           ///< b [m], between the wheels' contact points
    double max_wheel_speed = kInfinity;    ///< ground speed of either wheel [m/s]
    double max_wheel_acceleration = kInfinity;  ///< [m/s²]
  };
  std::optional<DifferentialDrive> differential_drive;  ///< empty: holonomic
};

/// A robot: an immutable tree of links and joints (section 4.1).
struct RobotModel {
  std::string name;
  Pose X_WB = Pose::Identity();    ///< pose of the base link frame in the world
  std::vector<Link> links;         ///< links[0] is the base
  std::vector<Joint> joints;       ///< any order; Topology::joint_order is base → tips
  std::vector<Dof> dofs;           ///< configuration dimensions
  Topology topology;
  /// Link pairs (a < b) that are never tested against each other for self-collision.
  /// Adjacent links (parent/child) are excluded unless the scene asks otherwise.
  std::vector<std::pair<int, int>> self_collision_excluded;
  /// (link, obstacle) pairs never tested against each other: a base bolted to its table, a
  /// gripper touching the part it holds. The obstacle is an index into Scene::obstacles.
  std::vector<std::pair<int, int>> obstacle_collision_excluded;
  int source_line = 0;
  /// The URDF file the robot was read from (<robot urdf="…">), "" for one of <link> and <joint>
  /// elements: its exclusions are then written <disable_collisions>, <disable_obstacle_collisions>.
  std::string urdf_file;
  /// A planar base declared in the scene (issue 16), else empty (dkp/ then infers one from two
  /// prismatic dimensions along world x and y).
  std::optional<PlanarBase> planar_base;

  int num_dofs() const { return static_cast<int>(dofs.size()); }
  int num_joints() const { return static_cast<int>(joints.size()); }
  int num_links() const { return static_cast<int>(links.size()); }
};

/// Obstacle pose o_i(t) = (x, y, z, yaw, pitch, roll) (section 4.2): position [m] and
/// Z-Y-X Euler angles [rad], R = Rz(yaw)·Ry(pitch)·Rx(roll).
struct PoseCoordinates {
  double x = 0, y = 0, z = 0, yaw = 0, pitch = 0, roll = 0;
};
Pose to_pose(const PoseCoordinates& c);

/// How an obstacle moves: a function of time t [s] to its pose in the world.
/// Implementations are immutable after construction and safe to call concurrently.
class ObstacleMotion {
 public:
  virtual ~ObstacleMotion() = default;
  /// X_WO(t): pose of the obstacle frame in the world at time t [s].
  virtual Pose pose(double t) const = 0;
  virtual bool is_static() const = 0;
};

/// The motion `motion` delayed by `delay` [s]: pose(t) = motion->pose(t − delay). It moves as
/// `motion` does, so the same σ bounds it (the copies of a <stream>, section 4.2).
std::shared_ptr<const ObstacleMotion> make_delayed_motion(std::shared_ptr<const ObstacleMotion> motion, double delay);

/// The maximum speed vector σ of a moving obstacle (section 4.2): bounds on the speed of the
/// obstacle frame's origin and on its angular speed, valid for all t.
struct MaxSpeed {
  double translational = 0; ///< [m/s]
  double rotational = 0;    ///< [rad/s]
};

struct Obstacle {
  std::string name;
  std::vector<Shape> shapes;                    ///< geometry in the obstacle frame
  std::shared_ptr<const ObstacleMotion> motion; ///< never null
  MaxSpeed sigma;                               ///< zero for static obstacles
  int source_line = 0;
  bool is_static() const { return motion->is_static(); }
};

/// Goal time windows, moving goals and via points (issue 17; the dissertation's future research,
/// lines 8102–8200). Kept apart from the rest of Task so that other additions merge easily.
///
/// A goal configuration that moves: q_goal(t) per configuration dimension, formulas of t
/// (muparser, as obstacle formulas). Implementations are immutable and safe to call concurrently.
class GoalMotion {
 public:
  virtual ~GoalMotion() = default;
  virtual Eigen::VectorXd position(double t) const = 0;   ///< [rad | m] per Dof
  virtual Eigen::VectorXd velocity(double t) const = 0;   ///< [rad/s | m/s] per Dof, d/dt of position
};

/// When the goal may be reached: the window [t_min, t_max] [s] (t="free": t_max = +∞, t_min the
/// start time). The planner returns the earliest arrival it can prove within it (arrival/).
/// [s] the latest arrival a free goal time (t="free") is searched for after the start.
constexpr double kFreeGoalSpan = 600;
struct GoalWindow {
  double t_min = 0;            ///< [s]
  double t_max = kInfinity;    ///< [s]
  bool free = false;           ///< t="free": as early as possible, no upper bound
};

/// A configuration the trajectory must pass (issue 17, item 3): a base point the search does
/// not move. At t (t_min = t_max) or within a window, where the earliest passage is taken.
/// The robot stops there (a pick or a place), or passes it with the velocity v (`velocity`).
struct Via {
  Eigen::VectorXd q;           ///< [rad | m] per Dof
  double t_min = 0, t_max = 0; ///< [s]
  int source_line = 0;
  Eigen::VectorXd v = Eigen::VectorXd();  ///< [rad/s | m/s] per Dof; empty: at rest
};

struct TaskTiming {
  std::optional<GoalWindow> goal_window;       ///< none: the goal time is Task::t_goal, fixed
  std::shared_ptr<const GoalMotion> moving_goal; ///< null: the goal is Task::q_goal
  std::vector<Via> vias;                       ///< in time order, each within (t_start, goal)
  int goal_line = 0;                           ///< the <goal> element's line (for messages)
  bool fixed() const { return !goal_window && !moving_goal && vias.empty(); }
};

/// A planning task (section 4.5): the robot rests at q_start at t_start and at q_goal at t_goal.
struct Task {
  std::string name;
  int robot = 0;                 ///< index into Scene::robots
  Eigen::VectorXd q_start;       ///< configuration, one value per Dof [rad | m]
  double t_start = 0;            ///< [s]
  Eigen::VectorXd q_goal;
  double t_goal = 0;             ///< [s], > t_start
  /// `priority` of <task>: in a team plan (teams/teams.h) a higher value is planned first.
  std::optional<int> priority;
  int source_line = 0;
  /// Issue 17: a goal window, a moving goal, via points. With a window, t_goal is the latest
  /// time the window allows that is finite (t_max, or for t="free" an upper bound the reader
  /// sets) and q_goal the goal at that time; the planner (arrival/) resolves both.
  TaskTiming timing;

  // --- Velocities at the ends (issue 16; seed 002's worlds start moving) ---
  // The base-point planner needs rest at both ends (section 4.5) and refuses a task that gives
  // another velocity; DKP (dkp/dkp.h) starts from v_start and, with goal_velocity_free, arrives
  // at whatever speed it has (the paper's study), else at v_goal.
  Eigen::VectorXd v_start;          ///< per Dof [rad/s | m/s]; empty = at rest
  Eigen::VectorXd v_goal;           ///< per Dof [rad/s | m/s]; empty = at rest
  bool goal_velocity_free = false;  ///< the goal is a position only (`<goal velocity="free">`)
  /// True when the task starts and ends at rest (what the base-point planner needs).
  bool at_rest_at_both_ends() const {
    return !goal_velocity_free && (v_start.size() == 0 || v_start.isZero(0)) && (v_goal.size() == 0 || v_goal.isZero(0));
  }
};

enum class TrajectoryType { CubicPointToPoint, BangBangPointToPoint, BangBangPath };
enum class SearchStrategy { BottomUp, TopDown, Best };
/// The planner of a task: the dissertation's base-point search (planner/) or DKP (dkp/, seed 002).
enum class PlannerKind { BasePoints, Dkp };
/// DKP's exploration modes (seed 002, section IV-D): A* with bias 1, bias 10, backtracking.
enum class DkpMode { Optimal, Greedy, Backtracking };

/// Every parameter of Table 8.1, with the dissertation's defaults (Table 9.1, converted to SI).
struct PlannerParameters {
  TrajectoryType trajectory_type = TrajectoryType::BangBangPath;
  double precision = 0.01;           ///< p [m]: max movement of any robot or obstacle point between rated instants
  double collision_factor = 1;       ///< f_c: global rating = f_c·r_c^e_c + f_t·r_t^e_t
  double collision_exponent = 1;     ///< e_c
  double torque_factor = 1;          ///< f_t
  double torque_exponent = 1;        ///< e_t
  double epsilon = 1e-3;             ///< ε of the ε-smaller relation (Def. 8.4)
  double zero = 0;                   ///< c_o: optimisation bound of the zero relation (Def. 8.5)
  double step_size_revolute = 10 * 3.14159265358979323846 / 180; ///< λ for revolute dimensions [rad]
  double step_size_prismatic = 0.01; ///< λ for prismatic dimensions [m]
  double step_size_time = 0.1;       ///< λ for the time dimension [s]
  double time_distance = 0.032;      ///< δ: minimal time between base points [s]
  SearchStrategy search = SearchStrategy::BottomUp;
  bool random_start = false;         ///< start the move list at a random dimension (BottomUp/TopDown only)
  int max_random = 10;               ///< number random: random moves allowed before failure
  int random_set = 25;               ///< random trajectories generated before the best is taken
  double time_limit = kInfinity;     ///< wall-clock limit [s]; stops with the best trajectory so far
  std::uint64_t seed = 1;

  // --- Which planner, and DKP's parameters (issue 16; seed 002, dkp/dkp.h) ---
  PlannerKind planner = PlannerKind::BasePoints;
  DkpMode dkp_mode = DkpMode::Optimal;
};

/// Camera for rendered frames; `automatic` frames the scene's bounding box.
struct CameraSettings {
  bool automatic = true;
  Eigen::Vector3d eye{3, -3, 2};     ///< [m]
  Eigen::Vector3d target{0, 0, 0};   ///< [m]
  Eigen::Vector3d up{0, 0, 1};
  double fov_deg = 40;               ///< vertical field of view [deg] (a picture setting, not a planning quantity)
};

/// Units a scene file is written in; the model holds SI values only.
struct Units {
  double length = 1;  ///< metres per file unit (m: 1, cm: 0.01, mm: 0.001)
  double angle = 1;   ///< radians per file unit (rad: 1, deg: π/180)
  std::string length_name = "m";
  std::string angle_name = "rad";
};

/// Optimisation after feasibility (issue 17, item 4; optimise/optimise.h): <parameters
/// optimise="energy:1,length:0.5" optimise_budget="5" clearance="0.05">. Empty: none.
struct OptimisationSettings {
  std::string criteria;     ///< criterion[:weight], comma separated; "" = no optimisation
  double budget = -1;       ///< [s] wall time of the optimisation; < 0: as long as planning took, at least 1 s
  double clearance = 0.05;  ///< [m] the distance the clearance criterion asks for
  int source_line = 0;      ///< the <parameters> element's line
};

/// A whole scene: robots, obstacles, tasks and planner parameters.
struct Scene {
  std::string name;                     ///< file stem, names outputs
  std::string source_file;              ///< path the scene was read from ("" if built in code)
  Units units;                          ///< what the file was written in
  Eigen::Vector3d gravity{0, 0, -9.81}; ///< [m/s²], world frame
  std::vector<RobotModel> robots;
  std::vector<Obstacle> obstacles;
  std::vector<Task> tasks;
  PlannerParameters parameters;
  OptimisationSettings optimisation;    ///< issue 17: what to optimise once the trajectory is feasible
  CameraSettings camera;
  /// The largest coordinate or size the reader met [m]: it bounds the precision p from below
  /// (io/limits.h), for the scene's own p and for one given on the command line.
  double extent = 0;
};

}  // namespace tvplan
