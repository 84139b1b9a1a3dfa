// tvplan — base-point trajectories and the exact trajectories generated from them (ch. 5).
//
// A base-point trajectory is what the planner edits (move, insert, delete base points);
// an exact Trajectory, generated from it, is what the ratings evaluate. Section i of a
// trajectory runs from base point i to base point i+1.
#pragma once

#include <memory>
#include <vector>

#include "model/model.h"

namespace tvplan {

/// A time configuration (q, t) (section 4.3).
struct BasePoint {
  Eigen::VectorXd q; ///< configuration [rad | m], one value per Dof
  double t = 0;      ///< [s]
  /// Boundary velocity [rad/s | m/s] per Dof, read on the first and last base point only
  /// (issue 17: a moving goal, a via with a velocity, a start in motion); empty = at rest.
  /// Every type takes it (make_trajectory); inner base points keep the type's own velocity.
  Eigen::VectorXd qd = Eigen::VectorXd();
};

/// Base points with strictly increasing times, at least δ apart (section 5.2). The first and
/// last are the task's start and goal; the robot rests there unless they give a velocity (qd).
struct BasePointTrajectory {
  std::vector<BasePoint> points;
  int num_sections() const { return static_cast<int>(points.size()) - 1; }
};

/// Position, velocity and acceleration of every configuration dimension at one time.
struct TrajectoryState {
  Eigen::VectorXd q;   ///< [rad | m]
  Eigen::VectorXd qd;  ///< [rad/s | m/s]
  Eigen::VectorXd qdd; ///< [rad/s² | m/s²]
};

/// A trajectory sampled at times t[i] (what the CSV holds, and what pictures and `verify` read).
/// states[i] holds q, q̇, q̈ per configuration dimension; effort[i] the torque/force per joint
/// [N·m | N] (empty vectors when unknown).
struct SampledTrajectory {
  std::vector<double> t;                 ///< [s], increasing
  std::vector<TrajectoryState> states;
  std::vector<Eigen::VectorXd> effort;
};

/// Per-dimension bounds on the position inside one section [rad | m].
struct SectionBounds {
  Eigen::VectorXd q_min, q_max;
};

/// An exact trajectory (chapter 5). Immutable once generated; evaluate() may be called concurrently.
class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual TrajectoryType type() const = 0;
  virtual const BasePointTrajectory& base_points() const = 0;
  int num_sections() const { return base_points().num_sections(); }
  double start_time() const { return base_points().points.front().t; }
  double end_time() const { return base_points().points.back().t; }
  /// State at time t (clamped to [start, end]; at rest outside).
  virtual void evaluate(double t, TrajectoryState& state) const = 0;
  /// The section containing t: i with t_i ≤ t < t_{i+1} (the last section includes its end).
  virtual int section_of(double t) const = 0;
  /// Tight (or conservative) bounds on q over section i, used by the dynamic collision test.
  virtual SectionBounds section_bounds(int section) const = 0;
  /// Maximal |q̇| per dimension over section i [rad/s | m/s], conservative.
  virtual Eigen::VectorXd section_max_speed(int section) const = 0;
  /// Maximal |q̈| per dimension over section i [rad/s² | m/s²], conservative (never below the
  /// true maximum). The default knows nothing and claims +∞, which is sound.
  virtual Eigen::VectorXd section_max_acceleration(int section) const {
    (void)section;
    return Eigen::VectorXd::Constant(base_points().points.front().q.size(), kInfinity);
  }
  /// The times in (t_a, t_b] where q̈ may jump (issue 21: the torque rating rates both sides
  /// of each, since a peak of the effort sits there), in increasing order, into `out` (cleared
  /// first). The default knows none, which only makes the torque rating rely on its sampling.
  virtual void switching_times(double t_a, double t_b, std::vector<double>& out) const {
    (void)t_a;
    (void)t_b;
    out.clear();
  }
  /// Sections whose exact motion changes when base point k changes: [first, last] inclusive
  /// (cubic and bang-bang point-to-point: k-1..k; bang-bang path: k-2..k+1, clipped).
  virtual std::pair<int, int> affected_sections(int base_point) const = 0;
  /// Per configuration dimension: 1 if `other` moves it over `section` exactly as this
  /// trajectory does — the same values bit for bit at every t in [t_i, t_{i+1}] (ends included),
  /// so also the same bounds and speeds. A move in one dimension leaves the others alike; the
  /// collision rating then reuses what it found for the links those move (CollisionRecord).
  /// The default claims nothing alike.
  virtual std::vector<char> dimensions_alike(int section, const Trajectory& other) const {
    (void)section;
    (void)other;
    return std::vector<char>(static_cast<size_t>(base_points().points.front().q.size()), 0);
  }
};

/// Generates the exact trajectory of `type` through the base points. `dofs` gives the
/// velocity/acceleration limits some types use to shape blends. The first and last base points'
/// qd (if given and not zero) are the velocities there: cubic point-to-point takes them as the
/// Hermite end tangents of its end sections, bang-bang point-to-point starts and ends its
/// trapezoids there, bang-bang path starts its first blend and ends its last one there. The
/// section bounds, speeds and accelerations stay exact extremes of the pieces (conservative). Throws InputError if the
/// base points are not strictly increasing in time or sizes disagree.
std::unique_ptr<Trajectory> make_trajectory(TrajectoryType type, const BasePointTrajectory& base_points,
                                            const std::vector<Dof>& dofs);

/// Samples `trajectory` every dt [s] from its start to its end inclusive (the last sample is
/// exactly at the end time; times are start + i·dt, computed without accumulating error).
/// Efforts are left empty. Throws InputError if dt is not positive.
SampledTrajectory sample_trajectory(const Trajectory& trajectory, double dt);

/// An exact Trajectory through the samples of a SampledTrajectory (sections = sample
/// intervals): cubic Hermite interpolation of q and q̇ between samples. Used by `verify` to
/// re-check a trajectory file without the base points that made it.
/// `acceleration_bound[d]` [per s²] must bound |q̈_d| of the motion the samples came from;
/// section_bounds and section_max_speed are then widened so they also bound that motion, not
/// only the interpolant: with g = motion − interpolant, g and g' vanish at both sample times
/// and |g''| ≤ M = acceleration_bound + max|H''|, so |g| ≤ M·h²/8 and |g'| ≤ M·h/2 on an
/// interval of length h. `type` is reported by type() (the type the samples were made with).
std::unique_ptr<Trajectory> make_sampled_trajectory(const SampledTrajectory& samples,
                                                    const Eigen::VectorXd& acceleration_bound, TrajectoryType type);

/// Allowed area of base point k (section 5.2, eq. 5.3): the interval its time may move in,
/// keeping δ to its neighbours, and per dimension the interval [q_lo, q_hi] within which the
/// exact trajectory is guaranteed to stay on its adjacent sections.
struct AllowedArea {
  double t_lo = 0, t_hi = 0;   ///< [s]
  Eigen::VectorXd q_lo, q_hi;  ///< [rad | m]
};
AllowedArea allowed_area(const BasePointTrajectory& base_points, int k, double delta);

/// Editing operations (section 5.2). Each returns false (and leaves the trajectory unchanged)
/// when the result would break strictly increasing times with spacing ≥ δ, or would move the
/// start or goal.
bool insert_base_point(BasePointTrajectory& bp, int before_index, const BasePoint& p, double delta);
bool delete_base_point(BasePointTrajectory& bp, int index);
bool move_base_point(BasePointTrajectory& bp, int index, const BasePoint& p, double delta);

/// The δ rule between two times t_a < t_b (section 5.2) as the planner checks a new base point
/// against its neighbours: t_b − t_a ≥ δ.
inline bool spaced(double t_a, double t_b, double delta) { return t_b - t_a >= delta; }

/// The planner's time move (section 8.2.1): shifts the times of the two base points of section
/// `section` by dt_first and dt_second [s]; a zero shift leaves that point unmoved and unchecked.
/// Keeps δ: a shifted first point no earlier than its predecessor + δ, a shifted second point no
/// later than its successor − δ, and the two spaced() by δ. Returns false, leaving bp unchanged,
/// if a rule breaks or the start or goal would shift.
bool shift_section_times(BasePointTrajectory& bp, int section, double dt_first, double dt_second, double delta);

}  // namespace tvplan
