// tvplan — RatingOrder (see rating_order.h).
#include "planner/rating_order.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "planner/global_rating.h"

namespace tvplan {

std::vector<double> RatingOrder::extended(const RatedTrajectory& r) const {
  return extended_section_ratings(r.mandatory, r.optimisation, p_.zero);
}

std::vector<double> RatingOrder::range_sequence(const std::vector<double>& all, int first, int last) const {
  return rating_sequence(std::vector<double>(all.begin() + first, all.begin() + last + 1), p_.zero);
}

bool RatingOrder::zero_values(const std::vector<double>& all) const {
  return std::none_of(all.begin(), all.end(), [&](double v) { return v > p_.zero; });
}

std::vector<double> RatingOrder::sequence(const RatedTrajectory& r, int first, int last) const {
  return range_sequence(extended(r), first, last);
}

std::vector<double> RatingOrder::sequence(const RatedTrajectory& r) const {
  return sequence(r.mandatory, r.optimisation);
}

std::vector<double> RatingOrder::sequence(const std::vector<double>& mandatory,
                                          const std::vector<double>& optimisation) const {
  return rating_sequence(extended_section_ratings(mandatory, optimisation, p_.zero), p_.zero);
}

bool RatingOrder::zero(const RatedTrajectory& r) const { return zero_values(extended(r)); }

int RatingOrder::max_rating(const RatedTrajectory& r) const {
  const std::vector<double> all = extended(r);
  int worst = -1;
  for (int s = 0; s < static_cast<int>(all.size()); ++s)
    if (all[s] > p_.zero && (worst < 0 || all[s] > all[worst])) worst = s;
  return worst;
}

double RatingOrder::worst_value(const RatedTrajectory& r) const {
  const std::vector<double> all = extended(r);
  return all.empty() ? p_.zero : *std::max_element(all.begin(), all.end());
}

// Section 8.3 gives λ' = λ·log_{λ+1}(r_max − c_o + 1) below the threshold r_max − c_o < λ, and
// λ' = λ above it; the threshold ρ of PlanOptions takes the place of the numerical value of λ.
double RatingOrder::step_factor(const RatedTrajectory& r) const {
  const double rho = options_.step_reduction_threshold;
  const double excess = worst_value(r) - p_.zero;
  if (rho <= 0 || excess >= rho || excess <= 0) return 1;
  return std::log1p(excess) / std::log1p(rho);
}

// ε reduced near the optimum by the factor λ'/λ of the step reduction, not below 10⁻³ε (our
// extension). Once the worst rating is below ε itself a move could only be accepted by reaching
// zero, so the search would stall just short of a solution; steps shrink with λ' and rating
// changes with them, so ε shrinks alike ("ideal if we could adjust the epsilon value on-the-fly
// during planning", 9.1.2). The floor keeps ε' bounded away from zero, which keeps the sequence
// of ε-smaller trajectories finite (8.1).
double RatingOrder::epsilon_for(const RatedTrajectory& t2) const {
  if (!options_.reduce_epsilon) return p_.epsilon;
  return p_.epsilon * std::max(step_factor(t2), 1e-3);
}

bool RatingOrder::smaller_than(const std::vector<double>& mandatory, const std::vector<double>& optimisation,
                               const Target& t) const {
  const std::vector<double> all = extended_section_ratings(mandatory, optimisation, p_.zero);
  return smaller(range_sequence(all, t.range.first, t.range.second), zero_values(all), t.sequence, false, t.epsilon);
}

bool RatingOrder::smaller_on(const RatedTrajectory& t1, const RatedTrajectory& t2, std::pair<int, int> range) const {
  if (zero(t2)) return false;
  return smaller_than(t1.mandatory, t1.optimisation,
                      Target{range, sequence(t2, range.first, range.second), epsilon_for(t2)});
}

bool RatingOrder::smaller_whole(const RatedTrajectory& t1, const RatedTrajectory& t2) const {
  return smaller(sequence(t1), zero(t1), sequence(t2), zero(t2), epsilon_for(t2));
}

bool RatingOrder::bounds_allowed() const { return options_.bounded_ratings && options_.optimisation.empty(); }

// Monotone: raising a section's rating makes the sorted sequence R1 larger element by element;
// then (8.1) of Def. 8.4 can only fail more, the prefix l of (8.2) can only shrink and its sums
// only fall, and "R1 is R2 with sections vanished" (n = l < m) for the raised ratings holds for
// the lower ones too; zero as a whole likewise. So a move is dropped at the worst rating W of ts
// where a section reaches it (k = 1 of (8.1)), at the k-th section reaching W when k sections
// tie, and where the largest ratings fall by too little for ε in (8.2).
Ceiling RatingOrder::ceiling(const RatedTrajectory& ts, std::pair<int, int> range) const {
  Ceiling c;
  if (!bounds_allowed() || zero(ts)) return c;
  auto target = std::make_shared<const Target>(Target{range, sequence(ts, range.first, range.second), epsilon_for(ts)});
  c.possible = [this, target](const std::vector<double>& mandatory) { return smaller_than(mandatory, {}, *target); };
  return c;
}

}  // namespace tvplan
