// tvplan — pictures: scene frame strips, configuration-space slices, joint plots.
//
// Nothing here reads scene files or knows the planner: callers hand in a Scene, a robot, a
// sampled trajectory (and, for c-space slices, a rating callback). Every function writes one
// PNG atomically (temporary file + rename) and throws InputError if it cannot. Output is
// deterministic: the same input gives a byte-identical PNG. Each options struct may carry a
// termination condition (not owned), asked between frames and between columns of cells;
// once it says stop, the function throws Terminated (termination.h) and writes nothing.
//
// 3-D frames go through the small OffscreenRenderer interface (OSMesa today, so that an EGL
// back end can replace it when Mesa drops OSMesa); 2-D drawing and text use cairo.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/model.h"
#include "termination/termination.h"
#include "trajectory/trajectory.h"

namespace tvplan {

// ---------------------------------------------------------------------------------------------
// Off-screen 3-D rendering back end.

/// A colour with components in [0, 1].
struct Rgb {
  float r = 0, g = 0, b = 0;
};

/// A perspective camera in the world frame.
struct RenderView {
  Eigen::Vector3d eye{3, -3, 2};   ///< [m]
  Eigen::Vector3d target{0, 0, 0}; ///< [m]
  Eigen::Vector3d up{0, 0, 1};
  double fov_deg = 40;             ///< vertical field of view [deg]
  double z_near = 0.01;            ///< [m], > 0
  double z_far = 100;              ///< [m], > z_near
};

/// 8-bit RGBA pixels, top row first (the PNG order), 4 bytes per pixel, straight alpha.
struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels; ///< width·height·4 bytes
  const std::uint8_t* at(int x, int y) const { return &pixels[(static_cast<size_t>(y) * width + x) * 4]; }
};

/// Draws lit triangle meshes and unlit lines into an off-screen buffer of fixed size.
/// One frame: begin_frame, any number of draw calls, read_rgba. Not thread-safe; one per thread.
class OffscreenRenderer {
 public:
  virtual ~OffscreenRenderer() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  /// Clears colour and depth to `background` and sets the camera (aspect = width/height).
  virtual void begin_frame(const RenderView& view, const Rgb& background) = 0;
  /// Draws `mesh` (vertices in the shape frame S) at pose X_WS, shaded by two directional
  /// lights. Normals are smoothed across edges flatter than a crease angle, so tessellated
  /// cylinders and spheres look round while boxes keep sharp edges. With opacity < 1 the mesh
  /// is blended over what is drawn so far and hides nothing drawn later: draw opaque meshes
  /// first. (Back faces go before front faces, which is exact for convex meshes.)
  virtual void draw_mesh(const TriangleMesh& mesh, const Pose& X_WS, const Rgb& colour, double opacity = 1) = 0;
  /// Draws unlit line segments (endpoints in pairs, world frame) `width_px` pixels wide.
  virtual void draw_lines(const std::vector<Eigen::Vector3d>& endpoints, const Rgb& colour, double width_px) = 0;
  /// The finished frame, top row first.
  virtual RgbaImage read_rgba() = 0;
};

/// The OSMesa (llvmpipe) back end: a compatibility-profile context with fixed-function GL.
/// Throws InputError if the size is not positive, exceeds OSMesa's maximum, or no context
/// can be created.
std::unique_ptr<OffscreenRenderer> make_osmesa_renderer(int width, int height);

// ---------------------------------------------------------------------------------------------
// Scene frame strips.

/// One robot and the trajectory it follows, for a strip.
struct RobotMotionView {
  const RobotModel* robot = nullptr;
  const SampledTrajectory* trajectory = nullptr;
};

struct StripOptions {
  int frames = 8;            ///< frames spread evenly over [first, last] trajectory time, both included
  int columns = 0;           ///< frames per row; 0: all in one row up to 4, else rows of 4
  int frame_width = 400;     ///< [px] of one frame in the PNG
  int frame_height = 300;    ///< [px]
  int supersample = 3;       ///< frames are rendered this many times larger and box-filtered down (anti-aliasing; lowered where the render buffer would exceed 16384 px a side or 36 Mpx)
  /// Camera override. Unset: scene.camera decides. If set (or scene.camera) with
  /// automatic = true, the scene is framed automatically looking along target − eye with that
  /// up vector and field of view; with automatic = false it is used as given.
  std::optional<CameraSettings> camera;
  bool floor_grid = true;
  /// Opacity of every obstacle in [0, 1]. Unset: opaque, except each obstacle that would hide
  /// more than 15 % of the robot in some frame (a cage, a wall in front): that one is drawn at
  /// 0.2 in every frame, so the robot shows through, and the legend names it.
  std::optional<double> obstacle_opacity;
  /// Automatic camera: also try the view turned by 90°, 180° and 270° about the up vector and
  /// take the one from which the obstacles hide least of the robot over the frames (the given
  /// direction unless another is clearly better). false: the given direction only.
  bool choose_side = true;
  std::string title;         ///< "" → "<scene name> — robot motion"
  const TerminationCondition* termination = nullptr;  ///< asked before every frame (and of the camera and opacity choices); null: never stops
};

/// Layout of a written strip (pixels of the PNG), returned for callers and tests.
struct StripLayout {
  int width = 0, height = 0;                 ///< whole PNG [px]
  std::vector<double> times;                 ///< [s] of each frame
  std::vector<std::array<int, 4>> frame_box; ///< x, y, w, h of each frame's 3-D image in the PNG [px]
  RenderView view;                           ///< the camera used for every frame
  int camera_turn_deg = 0;                   ///< automatic camera: its turn about up from the given direction (0, 90, 180, 270)
  double obstacle_opacity = 1;               ///< the lowest opacity used for an obstacle
  std::vector<double> obstacle_opacities;    ///< per scene obstacle, the opacity it was drawn with
};

/// Renders `options.frames` frames of the robots moving among the scene's obstacles and writes
/// them, labelled with their times, into one PNG at `path`. Throws InputError on bad input
/// (empty trajectory, size mismatch, bad options) or if the file cannot be written.
StripLayout render_scene_strip(const Scene& scene, const RobotModel& robot, const SampledTrajectory& trajectory,
                               const StripOptions& options, const std::string& path);
StripLayout render_scene_strip(const Scene& scene, const std::vector<RobotMotionView>& robots,
                               const StripOptions& options, const std::string& path);

/// The camera render_scene_strip uses: fitted to the bounding box of the robots' links over
/// the trajectories and of the obstacles over the same time span (plus the floor), unless the
/// camera settings in force say otherwise; automatic, from the side options.choose_side picks
/// (judged at the strip's frame times on small renders). `aspect` = width / height.
RenderView strip_view(const Scene& scene, const std::vector<RobotMotionView>& robots, const StripOptions& options,
                      double aspect);

/// What render_frame draws.
struct FrameContent {
  bool floor_grid = true;
  bool robots = true;
  bool obstacles = true;
  bool outlines = true;         ///< obstacles' edges drawn in a darker line, so thin ones stand out
  double obstacle_opacity = 1;  ///< in [0, 1]
  /// Per scene obstacle, its opacity in [0, 1] (0: not drawn); empty: obstacle_opacity for all.
  std::vector<double> obstacle_opacities;
};

/// One frame, rendered with `renderer` at time t into its buffer (white background, no
/// labels). Used by render_scene_strip; exposed for tests and other outputs (video frames).
RgbaImage render_frame(OffscreenRenderer& renderer, const Scene& scene, const std::vector<RobotMotionView>& robots,
                       double t, const RenderView& view, const FrameContent& content = {});

/// Fraction of the robots' pixels that the obstacles leave visible at time t (1 if the robots
/// cover no pixel), measured on small opaque renders with `renderer`.
double robot_visibility(OffscreenRenderer& renderer, const Scene& scene, const std::vector<RobotMotionView>& robots,
                        double t, const RenderView& view);

/// Configuration of a sampled trajectory at time t: cubic Hermite between samples when
/// velocities are present, else linear; clamped to the first/last sample outside.
Eigen::VectorXd configuration_at(const SampledTrajectory& trajectory, double t);

// ---------------------------------------------------------------------------------------------
// Configuration-space slices (dissertation figure 7.7: darker = worse rating).

/// Collision rating of configuration q at time t; 0 = free, larger = deeper in collision.
using ConfigurationRating = std::function<double(const Eigen::VectorXd& q, double t)>;

/// The class of a c-space cell, as the planner's criterion reads it (section 7.2).
enum class CspaceCell : std::uint8_t {
  Free,       ///< clear of every body by more than the precision p
  Near,       ///< free, but within p of a body (a near miss the planner may still prove free)
  Collision,  ///< the configuration intersects a body (rating with safety distance 0 > 0)
};

struct CspaceOptions {
  enum class Kind {
    JointJoint, ///< joint x_dof × joint y_dof at time `time`
    TimeJoint,  ///< time × joint y_dof
  };
  Kind kind = Kind::JointJoint;
  int x_dof = -1;             ///< JointJoint: dimension on the horizontal axis; -1: the one moving most
  int y_dof = -1;             ///< dimension on the vertical axis; -1: the (next) one moving most
  std::optional<double> time; ///< JointJoint: slice time [s]; unset: middle of the trajectory
  int resolution_x = 120;     ///< cells along the horizontal axis
  int resolution_y = 120;     ///< cells along the vertical axis
  int plot_width = 480;       ///< [px] of the shaded area
  int plot_height = 480;      ///< [px]
  double rating_scale = 0;    ///< rating drawn darkest; 0: the largest in the slice
  /// The rating with safety distance p (section 7.2). Where it is > 0 while render_cspace's
  /// `rating` (safety distance 0) is 0, the cell is Near. Empty: no near class, and every
  /// cell rated > 0 is Collision.
  ConfigurationRating near_rating;
  double precision = 0;       ///< p [m] that near_rating uses, named in the legend
  std::string title;          ///< "" → names the slice
  const TerminationCondition* termination = nullptr;  ///< asked before every column of cells; null: never stops
};

/// Where the shaded area landed in the PNG and what its axes span, for callers and tests.
/// Cell (ix, iy) covers pixels plot_x + [ix, ix+1)·plot_w/nx, rows counted from the top for
/// the upper end of the vertical axis.
struct CspaceLayout {
  int width = 0, height = 0;      ///< whole PNG [px]
  int plot_x = 0, plot_y = 0;     ///< top-left of the shaded area [px]
  int plot_w = 0, plot_h = 0;     ///< [px]
  double x_min = 0, x_max = 0;    ///< horizontal axis range [rad | m | s] (SI, as rated)
  double y_min = 0, y_max = 0;    ///< vertical axis range [rad | m]
  int x_dof = -1, y_dof = -1;     ///< x_dof = -1 for the time axis
  double time = 0;                ///< JointJoint: slice time [s]
  double max_rating = 0;          ///< largest rating found in the slice
  std::vector<CspaceCell> cells;  ///< class of every cell, row-major, row 0 at the bottom of the vertical axis
};

/// Rates every cell centre of the slice with `rating` (the other dimensions following the
/// trajectory: at `time` for JointJoint, at each cell's time for TimeJoint) and draws it with
/// the trajectory, its base points (optional), start and goal overlaid, axes in deg (revolute),
/// m (prismatic) and s. `rating` should use safety distance 0, so that Collision means the
/// configuration intersects a body. A cell the trajectory crosses (where the slice holds the
/// trajectory's own configuration: every TimeJoint cell on it, JointJoint cells where the
/// other dimensions equal the slice's) is rated at the trajectory's configuration nearest its
/// centre instead: the shade under the line is what the planner's trajectory meets, so a
/// trajectory proven free never crosses Collision. Throws InputError on bad options or if the
/// file cannot be written.
CspaceLayout render_cspace(const RobotModel& robot, const SampledTrajectory& trajectory,
                           const BasePointTrajectory* base_points, const ConfigurationRating& rating,
                           const CspaceOptions& options, const std::string& path);

/// The dimensions render_cspace picks by default: ordered by how far they move along the
/// trajectory relative to their limit span (largest first; ties: lower index first).
std::vector<int> dofs_by_motion(const RobotModel& robot, const SampledTrajectory& trajectory);

// ---------------------------------------------------------------------------------------------
// Joint plots (dissertation figure 9.11: torque over time against its limit).

struct PlotOptions {
  int panel_width = 360;   ///< [px] of one panel's plot area
  int panel_height = 110;  ///< [px]
  std::string title;       ///< "" → "<robot name> — joint positions, velocities, torques"
};

/// One row per joint: position, velocity and (if the trajectory carries effort) torque/force
/// over time, with the joint's limits dashed; torque beyond its limit ±θ_j drawn in red.
/// Joint values follow the dependency functions (Def. 4.6). Throws InputError on bad input or
/// if the file cannot be written.
void render_plots(const RobotModel& robot, const SampledTrajectory& trajectory, const PlotOptions& options,
                  const std::string& path);

// ---------------------------------------------------------------------------------------------
// Team pictures (seed 001): the paths of a team of planar robots and its constraint graph.

/// The colour of member k of a team in every team picture (and in strips of several robots,
/// where each robot's links take its colour): distinct hues, cycling after eight.
Rgb team_colour(int member);

/// A planar robot: its joints are exactly two prismatic configuration dimensions (a disk on x, y
/// as in scenes/teams/), so that its top view shows all of its motion.
bool is_planar_robot(const RobotModel& robot);

/// A robot whose motion the top view shows (render_team_paths): a planar robot, or any robot with
/// a <planar_base> (issue 16: a differential drive, a mobile manipulator), whose path is its
/// base's and whose footprint is every link projected onto the floor.
bool has_top_view(const RobotModel& robot);

struct TeamPathsOptions {
  int plot_size = 640;  ///< [px] of the plot area's longer side (metres are equal on both axes)
  /// Times [s] at which every robot's footprint (all its links projected onto the floor) is drawn
  /// over its path in the time's colour, and moving obstacles are drawn at these times instead of
  /// six instants (a single robot's top view: the frame times of its strip). Empty: none.
  std::vector<double> frame_times;
  std::string title;    ///< "" → "<scene name> — paths of the team (colour: time)"
  /// A robot standing still for longer than this [s] (between its first motion and its last)
  /// gets a ring with the time it waits.
  double min_wait = 0.5;
  const TerminationCondition* termination = nullptr;  ///< asked before every robot; null: never stops
};

/// Where the plot landed, for callers and tests: world (x, y) [m] → pixel via to_px.
struct TeamPathsLayout {
  int width = 0, height = 0;         ///< whole PNG [px]
  int plot_x = 0, plot_y = 0, plot_w = 0, plot_h = 0;
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  ///< [m]
  double t_min = 0, t_max = 0;       ///< [s] of the colour scale
  std::array<double, 2> to_px(double x, double y) const;
  std::vector<std::vector<Eigen::Vector2d>> paths;  ///< per robot, its reference point at every sample [m]
  /// per robot, per TeamPathsOptions::frame_times, its reference point then [m]
  std::vector<std::vector<Eigen::Vector2d>> frame_positions;
  std::vector<int> waits;            ///< per robot, the waits marked
};

/// The reference point of a planar robot: the world (x, y) [m] of its last link's frame; of a
/// robot with a <planar_base>: the frame of the link its base joints (x, y, heading) carry.
Eigen::Vector2d planar_position(const RobotModel& robot, const Eigen::VectorXd& q);

/// A top view (looking down −z) of every robot's path among the obstacles: each path coloured
/// by time on one scale for the team (a colour bar), the robots' bodies outlined at their starts
/// and filled at their goals in their team_colour and labelled with their names, waits ringed.
/// Obstacles whose height range overlaps the robots' are drawn as their footprints (moving ones
/// at several instants, fading, or at the frame times). Every robot must have a top view
/// (has_top_view). Throws InputError on bad input or
/// if the file cannot be written; Terminated once options.termination says stop.
TeamPathsLayout render_team_paths(const Scene& scene, const std::vector<RobotMotionView>& robots,
                                  const TeamPathsOptions& options, const std::string& path);

/// The priority constraints of a team (seed 001, section 3.2) as a graph.
struct ConstraintGraphView {
  std::vector<std::string> names;              ///< per member
  std::vector<std::array<int, 2>> constraints; ///< (higher, lower): p_higher > p_lower, an arrow higher → lower
  std::vector<int> on_cycle;                   ///< members on a cycle of the graph
  std::vector<int> order;                      ///< the order found, highest priority first (may be empty)
  std::string note;                            ///< a line under the title ("" → none), e.g. where the constraints come from
};

struct ConstraintGraphOptions {
  int size = 520;      ///< [px] of the square the nodes are laid out in
  std::string title;   ///< "" → "priority constraints"
};

struct ConstraintGraphLayout {
  int width = 0, height = 0;                  ///< whole PNG [px]
  std::vector<std::array<double, 2>> centre;  ///< per member, its node's centre [px]
  double radius = 0;                          ///< of every node [px]
};

/// The members as nodes on a circle (in the order found, highest priority at the top, clockwise)
/// in their team_colour, each constraint an arrow from the higher to the lower priority, members
/// on a cycle ringed in red (and arrows between two of them red); a legend says what arrows and
/// rings mean. Throws InputError on bad
/// input (a member index out of range) or if the file cannot be written.
ConstraintGraphLayout render_constraint_graph(const ConstraintGraphView& graph, const ConstraintGraphOptions& options,
                                              const std::string& path);

}  // namespace tvplan
