// tvplan — the per-link collision value C_l of section 7.2 (used by rate_configuration).
#pragma once

#include <vector>

#include "collision/collision.h"

namespace tvplan::detail {

/// C_l of link l of the placed bodies with safety distance d ≥ 0 [m], against its tested obstacles
/// and its active rating partners (`active` null: every link). Reads and updates
/// data.rating_witness; counts its leaf pairs in data.triangle_tests.
double link_collision_value(const CollisionWorld& world, CollisionData& data, int l, double d,
                            const std::vector<char>* active);

}  // namespace tvplan::detail
