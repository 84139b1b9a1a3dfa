// Base-point trajectories (dissertation section 5.2): allowed areas and the editing
// operations the planner uses (add, delete, and move = delete + add).

#include <algorithm>
#include <cmath>
#include <string>

#include "trajectory/detail/allowed_area.h"
#include "trajectory/trajectory.h"

namespace tvplan {
namespace {

int num_points(const BasePointTrajectory& bp) { return static_cast<int>(bp.points.size()); }

void check_index(const BasePointTrajectory& bp, int k, const char* what) {
  if (k < 0 || k >= num_points(bp))
    throw InputError(std::string(what) + ": base point index " + std::to_string(k) + " outside [0, " +
                     std::to_string(num_points(bp) - 1) + "]");
}

void check_delta(double delta) {
  if (!(delta >= 0) || !std::isfinite(delta))
    throw InputError("time distance delta must be a finite number >= 0, got " + std::to_string(delta));
}

void check_point(const BasePointTrajectory& bp, const BasePoint& p, const char* what) {
  if (!bp.points.empty() && p.q.size() != bp.points.front().q.size())
    throw InputError(std::string(what) + ": base point has " + std::to_string(p.q.size()) +
                     " configuration values, the trajectory " + std::to_string(bp.points.front().q.size()));
  if (!std::isfinite(p.t) || !p.q.allFinite())
    throw InputError(std::string(what) + ": base point time and configuration must be finite");
}

// Per dimension hull of the configurations of base points [first, last], clipped to the
// existing indices (eq. 5.3 sets ω_i = ω_0 for i < 0 and ω_i = ω_m for i > m, which adds
// nothing to a hull already containing ω_0 or ω_m).
SectionBounds hull(const BasePointTrajectory& bp, int first, int last) {
  first = std::max(first, 0);
  last = std::min(last, num_points(bp) - 1);
  SectionBounds h{bp.points[first].q, bp.points[first].q};
  for (int i = first + 1; i <= last; ++i) {
    h.q_min = h.q_min.cwiseMin(bp.points[i].q);
    h.q_max = h.q_max.cwiseMax(bp.points[i].q);
  }
  return h;
}

}  // namespace

namespace trajectory_detail {

// Eq. 5.3 (dissertation indexing, S_i from b_{i-1} to b_i):
//   ω_i − δ_min_i = min(ω_{i-2}, ω_{i-1}, ω_i, ω_{i+1}),  ω_i + δ_max_i = max(...same...).
// tvplan section s is S_{s+1}, so its area is the hull of base points s-1 .. s+2.
SectionBounds section_allowed_area(const BasePointTrajectory& bp, int section) {
  if (section < 0 || section >= bp.num_sections())
    throw InputError("section_allowed_area: section " + std::to_string(section) + " outside [0, " +
                     std::to_string(bp.num_sections() - 1) + "]");
  return hull(bp, section - 1, section + 2);
}

// Eq. 5.3: ε_min_i = ω_i − max(ω_i − δ_min_i, ω_{i+1} − δ_min_{i+1}), ε_max alike with min,
// i.e. the intersection of the δ-areas of the sections ending and starting at b_i; zero at
// the start and goal (eq. 5.1 with ε = 0 there).
SectionBounds epsilon_area(const BasePointTrajectory& bp, int k) {
  check_index(bp, k, "epsilon_area");
  if (k == 0 || k == num_points(bp) - 1) return SectionBounds{bp.points[k].q, bp.points[k].q};
  SectionBounds before = section_allowed_area(bp, k - 1), after = section_allowed_area(bp, k);
  return SectionBounds{before.q_min.cwiseMax(after.q_min), before.q_max.cwiseMin(after.q_max)};
}

}  // namespace trajectory_detail

AllowedArea allowed_area(const BasePointTrajectory& bp, int k, double delta) {
  check_index(bp, k, "allowed_area");
  check_delta(delta);
  const int last = num_points(bp) - 1;
  AllowedArea a;
  // Start and goal times are fixed by the task (section 4.5); inner base points keep δ to
  // their neighbours (section 5.2).
  if (k == 0 || k == last) {
    a.t_lo = a.t_hi = bp.points[k].t;
  } else {
    a.t_lo = bp.points[k - 1].t + delta;
    a.t_hi = bp.points[k + 1].t - delta;
  }
  // The union of the δ-areas of the adjacent sections k-1 and k: hull of base points k-2 .. k+2.
  SectionBounds h = hull(bp, k - 2, k + 2);
  a.q_lo = std::move(h.q_min);
  a.q_hi = std::move(h.q_max);
  return a;
}

// "Adding a base point" (section 5.1) between base points before_index-1 and before_index.
// The planner inserts only inside the trajectory; a new first or last point would replace the
// task's start or goal.
bool insert_base_point(BasePointTrajectory& bp, int before_index, const BasePoint& p, double delta) {
  check_delta(delta);
  check_point(bp, p, "insert_base_point");
  if (before_index < 0 || before_index > num_points(bp))
    throw InputError("insert_base_point: position " + std::to_string(before_index) + " outside [0, " +
                     std::to_string(num_points(bp)) + "]");
  if (before_index == 0 || before_index == num_points(bp)) return false;
  const double t_lo = bp.points[before_index - 1].t + delta, t_hi = bp.points[before_index].t - delta;
  // Strictly increasing times even when δ = 0.
  if (!(p.t >= t_lo && p.t <= t_hi && p.t > bp.points[before_index - 1].t && p.t < bp.points[before_index].t))
    return false;
  bp.points.insert(bp.points.begin() + before_index, p);
  return true;
}

// "Deleting the base point number i: nothing else changes" (section 5.1). Neighbours only
// move further apart, so the δ rule cannot break; start and goal stay.
bool delete_base_point(BasePointTrajectory& bp, int index) {
  check_index(bp, index, "delete_base_point");
  if (index == 0 || index == num_points(bp) - 1) return false;
  bp.points.erase(bp.points.begin() + index);
  return true;
}

// Moving = deleting and inserting with a new time and configuration (section 5.1); the new
// time must keep δ to both neighbours, so the order of the base points is unchanged.
namespace {

// The δ rule against a neighbour as the editing operations and the time move check it.
bool after_by(double t, double t_prev, double delta) { return t >= t_prev + delta; }
bool before_by(double t, double t_next, double delta) { return t <= t_next - delta; }

}  // namespace

bool move_base_point(BasePointTrajectory& bp, int index, const BasePoint& p, double delta) {
  check_delta(delta);
  check_index(bp, index, "move_base_point");
  check_point(bp, p, "move_base_point");
  BasePoint& b = bp.points[index];
  if (index == 0 || index == num_points(bp) - 1) {
    // Start and goal are fixed; "moving" them onto themselves changes nothing.
    return p.t == b.t && p.q == b.q;
  }
  const double t_prev = bp.points[index - 1].t, t_next = bp.points[index + 1].t;
  if (!(after_by(p.t, t_prev, delta) && before_by(p.t, t_next, delta) && p.t > t_prev && p.t < t_next)) return false;
  b = p;
  return true;
}

bool shift_section_times(BasePointTrajectory& bp, int section, double dt_first, double dt_second, double delta) {
  check_delta(delta);
  check_index(bp, section, "shift_section_times");
  check_index(bp, section + 1, "shift_section_times");
  const bool first = dt_first != 0, second = dt_second != 0;
  if ((first && section == 0) || (second && section + 2 == num_points(bp))) return false;
  const double t_first = bp.points[section].t + dt_first, t_second = bp.points[section + 1].t + dt_second;
  if (first && !after_by(t_first, bp.points[section - 1].t, delta)) return false;
  if (second && !before_by(t_second, bp.points[section + 2].t, delta)) return false;
  if (!spaced(t_first, t_second, delta)) return false;
  bp.points[section].t = t_first;
  bp.points[section + 1].t = t_second;
  return true;
}

}  // namespace tvplan
