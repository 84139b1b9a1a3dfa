// tvplan — moveSection() and moveInterval() of section 8.2.1.
#pragma once

#include "planner/search_context.h"

namespace tvplan {

/// moveSection() of section 8.2.1 on section s of `to`, with the move list ctx.list. For each
/// tuple of the list the section is moved from the anchor by λ', 2λ', 4λ', … as long as every
/// step gives an ε-smaller trajectory than the best so far. "First" search takes the first
/// improving tuple, moves its dimension to the front of the list and scans again from the new
/// trajectory; "best" search scans the whole list from the same anchor, takes the best result
/// and scans again from it. With `escalate`, when no tuple improves at λ' the list is tried
/// again at 2λ', 4λ', … (PlanOptions::step_escalations); without, once at 2λ'.
/// Returns whether it moved; `tn` is the result (= to if not).
bool move_section(SearchContext& ctx, RatedTrajectory& tn, const RatedTrajectory& to, int s, bool escalate);

/// moveInterval() of section 8.2.1: regenerates the move list, moves the worst section of
/// [first, last], then its neighbours outwards as long as they move, and repeats with the new
/// worst section. Returns whether it moved; `tn` is the result.
bool move_interval(SearchContext& ctx, RatedTrajectory& tn, const RatedTrajectory& to, int first, int last);

/// The common end of addSection and deleteSection (8.2.2, 8.2.3): re-adjusts the changed
/// trajectory `tt` by moveInterval over all sections (unless it is already zero) and accepts
/// it into `tn` if it is then ε-smaller than `to` as a whole, or zero.
bool readjust_and_accept(SearchContext& ctx, RatedTrajectory& tn, const RatedTrajectory& to, RatedTrajectory tt);

}  // namespace tvplan
