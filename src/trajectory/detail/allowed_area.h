// tvplan — the allowed areas of a base-point trajectory per section and per base point
// (dissertation section 5.2, eqs. 5.1–5.3), finer-grained than the contract's allowed_area().
//
// Index convention: section s of tvplan runs from base point s to s+1; the dissertation's
// section S_i runs from b_{i-1} to b_i, so tvplan section s is the dissertation's S_{s+1}.
#pragma once

#include "trajectory/trajectory.h"

namespace tvplan {
namespace trajectory_detail {

/// The δ-area of section s (eqs. 5.2, 5.3): per dimension the hull of the configurations of
/// base points s-1, s, s+1, s+2 (indices clipped to the start and goal, as the text sets
/// ω_i = ω_0 for i < 0 and ω_i = ω_m for i > m). Every exact trajectory type stays inside it
/// on [t_s, t_{s+1}].
SectionBounds section_allowed_area(const BasePointTrajectory& bp, int section);

/// The ε-area of base point k (eqs. 5.1, 5.3): [ω_k − ε_min, ω_k + ε_max] per dimension, the
/// intersection of the δ-areas of the two sections meeting at k. Zero width at the start and
/// goal, where the exact trajectory must hit the base point.
SectionBounds epsilon_area(const BasePointTrajectory& bp, int k);

}  // namespace trajectory_detail
}  // namespace tvplan
