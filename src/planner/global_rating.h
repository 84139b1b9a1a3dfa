// tvplan — the global trajectory rating of section 8.1: the extended rating of a section
// (Def. 8.3), the rating sequence of a trajectory, the ε-smaller relation (Def. 8.4) and the
// zero relation (Def. 8.5).
//
// The OCR text of these definitions is badly garbled; what follows is our reconstruction,
// checked against the prose around each definition (see the comments in global_rating.cpp).
#pragma once

#include <vector>

#include "model/model.h"
#include "rating/rating.h"

namespace tvplan {

/// The mandatory rating of one section (Def. 8.2 restricted to the mandatory ratings):
/// f_c·r_c^e_c + f_t·r_t^e_t + f_l·r_l^e_l, with f_l = e_l = 1 for the limit rating (see
/// global_rating.cpp). A rating of exactly zero contributes zero whatever its exponent
/// (zero means "constraint fulfilled", and 0^0 would otherwise make it one).
double mandatory_rating(const SectionRating& r, const PlannerParameters& parameters);

/// f·r^e with the convention above (0 ↦ 0).
double weighted_rating(double r, double factor, double exponent);

/// Extended rating R^e_i of every section (Def. 8.3). `mandatory[i]` is the combined mandatory
/// rating of section i, `optimisation[i]` the combined optimisation rating Σ f_j r_j^e_j
/// (higher is better; pass an empty vector when there is none). While any section has a
/// nonzero mandatory rating, R^e_i = mandatory[i]; once all are zero, R^e_i = −optimisation[i].
/// Values below the bound c_o are raised to c_o.
std::vector<double> extended_section_ratings(const std::vector<double>& mandatory,
                                             const std::vector<double>& optimisation, double c_o);

/// The rating sequence of Def. 8.3 over `values` (extended section ratings): the values that
/// are not c_o (i.e. above it), sorted worst first (descending).
std::vector<double> rating_sequence(const std::vector<double>& values, double c_o);

/// The ε-smaller relation R1 <ε R2 of Def. 8.4 on two rating sequences, each sorted
/// descending. Requires ε > 0 for the planner to terminate; the relation itself accepts ε ≥ 0.
/// False when R2 is empty (nothing is smaller than a zero rating).
bool epsilon_smaller(const std::vector<double>& r1, const std::vector<double>& r2, double epsilon);

/// The function `smaller(T1, T2)` of section 8.1: false if T2 is already zero; true if T1 is
/// zero or R1 <ε R2. `zero1`/`zero2` are the zero relations (Def. 8.5) of the whole
/// trajectories, `r1`/`r2` the rating sequences the comparison is restricted to (the sections
/// a local change affects, or all sections).
bool smaller(const std::vector<double>& r1, bool zero1, const std::vector<double>& r2, bool zero2, double epsilon);

/// A total preorder used where the dissertation asks for "the best" of several trajectories
/// (randomised section movement, the best trajectory kept for a time limit): lexicographic on
/// the descending rating sequences, so the worst section decides first; a shorter sequence
/// wins a tie of its common prefix (fewer unfulfilled sections).
bool lexicographically_better(const std::vector<double>& r1, const std::vector<double>& r2);

}  // namespace tvplan
