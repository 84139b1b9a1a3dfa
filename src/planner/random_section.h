// tvplan — randomSection() of section 8.2.4: the randomised movement out of a local minimum.
#pragma once

#include "planner/search_context.h"

namespace tvplan {

/// randomSection() of section 8.2.4 on section s of `to`: a random configuration ω_r (from
/// ctx.random) for the middle time t_r of section s, applied to every inner base point with the
/// weight of its time distance from t_r relative to that of the start (before t_r) or the goal
/// (after it):  ω_j ← (Δt_j/Δt_0)·ω_j + (1 − Δt_j/Δt_0)·ω_r  (Δt_m in place of Δt_0 after t_r).
/// Times are not changed. Of random_set such trajectories the best is taken; then more are made
/// as long as each is better than the one taken (at most another 10·random_set). With one
/// section a base point is added at t_r first. Returns false if that is impossible (δ) or
/// nothing could be rated (termination); `tn` is the result. Not an improvement necessarily.
bool random_section(SearchContext& ctx, RatedTrajectory& tn, const RatedTrajectory& to, int s);

}  // namespace tvplan
