// tvplan — addSection() of section 8.2.2 (see add_section.h).
#include "planner/add_section.h"

#include <algorithm>
#include <cmath>

#include "planner/move_section.h"

namespace tvplan {

BasePoint on_trajectory(const RatedTrajectory& r, double t) {
  TrajectoryState state;
  r.exact->evaluate(t, state);
  return BasePoint{state.q, t};
}

namespace {

/// The one-section case: two base points at the thirds.
bool add_at_thirds(SearchContext& ctx, RatedTrajectory& tn, const RatedTrajectory& to, int s) {
  const double delta = ctx.parameters.time_distance;
  const double t0 = to.bp.points[s].t, t1 = to.bp.points[s + 1].t;
  const double ta = t0 + (t1 - t0) / 3, tb = t0 + 2 * (t1 - t0) / 3;
  if (!spaced(t0, ta, delta) || !spaced(ta, tb, delta) || !spaced(tb, t1, delta)) return false;
  BasePointTrajectory bp = to.bp;
  bp.points.insert(bp.points.begin() + s + 1, {on_trajectory(to, ta), on_trajectory(to, tb)});
  return readjust_and_accept(ctx, tn, to, ctx.evaluator.derive_structural(to, std::move(bp), s + 1, 2));
}

}  // namespace

bool add_section(SearchContext& ctx, RatedTrajectory& tn, const RatedTrajectory& to, int s) {
  if (to.num_sections() == 1) return add_at_thirds(ctx, tn, to, s);
  const double delta = ctx.parameters.time_distance;
  const double t0 = to.bp.points[s].t, t1 = to.bp.points[s + 1].t;
  const double middle = t0 + (t1 - t0) / 2;
  if (!spaced(t0, middle, delta) || !spaced(middle, t1, delta)) return false;
  // Our extension (PlanOptions::add_at_worst_instant): first where the section is worst, kept
  // δ away from its ends; if that is not accepted, the dissertation's middle.
  std::vector<double> times;
  const double worst = to.ratings[s].worst_time;
  if (ctx.options.add_at_worst_instant && std::isfinite(worst)) {
    const double t = std::clamp(worst, t0 + delta, t1 - delta);
    if (std::abs(t - middle) > delta) times.push_back(t);
  }
  times.push_back(middle);
  for (double t : times) {
    BasePointTrajectory bp = to.bp;
    bp.points.insert(bp.points.begin() + s + 1, on_trajectory(to, t));
    if (readjust_and_accept(ctx, tn, to, ctx.evaluator.derive_structural(to, std::move(bp), s + 1, 1))) return true;
  }
  return false;
}

}  // namespace tvplan
