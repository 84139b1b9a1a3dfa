// tvplan — addSection() (section 8.2.2) and deleteSection() (section 8.2.3).
#pragma once

#include "planner/search_context.h"

namespace tvplan {

/// addSection() of section 8.2.2 on section s of `to`: a base point on the exact trajectory at
/// the section's middle (first at its worst instant, PlanOptions::add_at_worst_instant; two at
/// the thirds if the trajectory has one section), each at least δ from its neighbours, then
/// moveInterval over the whole trajectory; accepted into `tn` if then ε-smaller than `to` as a
/// whole, or zero.
bool add_section(SearchContext& ctx, RatedTrajectory& tn, const RatedTrajectory& to, int s);

/// deleteSection() of section 8.2.3 on section s of `to`: drops the section's later base point
/// (the earlier one if the later is the goal), then moveInterval; accepted as addSection is.
bool delete_section(SearchContext& ctx, RatedTrajectory& tn, const RatedTrajectory& to, int s);

/// The base point of the exact trajectory of r at time t.
BasePoint on_trajectory(const RatedTrajectory& r, double t);

}  // namespace tvplan
