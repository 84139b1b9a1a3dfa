// tvplan — the elementary move of section 8.2.1: the move list generateList() and move().
#pragma once

#include <utility>
#include <vector>

#include "planner/search_context.h"

namespace tvplan {

/// generateList() of section 8.2.1: 8 tuples (dp, dn) ∈ {−1,0,1}² \ {(0,0)} per dimension, the
/// dimensions bottom-up or top-down through the robot's topology (ctx.list_order; time last, as
/// dimension n), starting at a random dimension of that cyclic order with random_start (first
/// search only; draws one number from ctx.random).
std::vector<MoveTuple> generate_list(SearchContext& ctx);

/// listRemove + listInsert: the tuples of dimension `dim` go to the front (stable).
void move_to_front(std::vector<MoveTuple>& list, int dim);

/// move() of section 8.2.1: `to` = `from` with section s moved in dimension mt.dim by
/// (dp, dn)·λ·scale; `changed` receives the indices of the base points that changed. Start and
/// goal never move; configurations are clipped to the dimension's limits (a move the clipping
/// cancels completely is impossible); times keep δ (shift_section_times). False if impossible.
bool move(const SearchContext& ctx, const BasePointTrajectory& from, int s, const MoveTuple& mt, double scale,
          BasePointTrajectory& to, std::vector<int>& changed);

/// The sections the ε-smaller relation is restricted to when section s is moved: those affected
/// by its movable base points (section 8.1, end; 8.2.1). Empty (first > second) if none move.
std::pair<int, int> compare_range(const RatedTrajectory& r, int s);

/// Whether two base points are the same bit for bit.
inline bool same_point(const BasePoint& a, const BasePoint& b) { return a.t == b.t && a.q == b.q; }

}  // namespace tvplan
