// tvplan — global trajectory rating (section 8.1, Def. 8.2–8.5).
#include "planner/global_rating.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace tvplan {

double weighted_rating(double r, double factor, double exponent) {
  // Def. 8.2: f_j·r_j^e_j with f_j, e_j ≥ 0. A fulfilled constraint (r = 0) must stay zero so
  // that the zero relation can be reached; std::pow(0, 0) would be 1.
  if (r <= 0) return 0;
  return factor * std::pow(r, exponent);
}

// The limit rating r_l (limit_rating.h) is not in the dissertation, so Table 8.1 has no factor
// for it: f_l = e_l = 1, fixed. It is graded in the same unit as r_t (relative excess over a
// limit), and with e_l = 1 a section twice as far over counts twice; the torque factor is not
// reused so that a scene tuning f_t, e_t for its torques does not change how its speed limits
// weigh. With no limit declared r_l is 0 and the sum is the dissertation's.
constexpr double kLimitFactor = 1, kLimitExponent = 1;

double mandatory_rating(const SectionRating& r, const PlannerParameters& p) {
  return weighted_rating(r.collision, p.collision_factor, p.collision_exponent) +
         weighted_rating(r.torque, p.torque_factor, p.torque_exponent) +
         weighted_rating(r.limits, kLimitFactor, kLimitExponent);
}

std::vector<double> extended_section_ratings(const std::vector<double>& mandatory,
                                             const std::vector<double>& optimisation, double c_o) {
  // Def. 8.3: as long as some section has an unfulfilled mandatory constraint, only the
  // mandatory ratings count; once every section fulfils them, only the optimisation ratings
  // count, with a negative sign (an optimisation rating grows as the criterion improves).
  // Values below the bound c_o are c_o.
  const bool mandatory_phase = std::any_of(mandatory.begin(), mandatory.end(), [](double m) { return m > 0; });
  std::vector<double> values(mandatory.size());
  for (size_t i = 0; i < mandatory.size(); ++i) {
    double v = mandatory_phase ? mandatory[i] : (optimisation.empty() ? 0.0 : -optimisation[i]);
    values[i] = std::max(v, c_o);
  }
  return values;
}

std::vector<double> rating_sequence(const std::vector<double>& values, double c_o) {
  // Def. 8.3: R^e is the sequence of the section ratings that are not c_o, sorted so that
  // R_s(i) ≥ R_s(j) for i < j. Values are never below c_o (see above), so "not c_o" is "> c_o".
  std::vector<double> seq;
  seq.reserve(values.size());
  for (double v : values)
    if (v > c_o) seq.push_back(v);
  std::sort(seq.begin(), seq.end(), std::greater<double>());
  return seq;
}

bool epsilon_smaller(const std::vector<double>& r1, const std::vector<double>& r2, double epsilon) {
  // Def. 8.4, reconstructed from the garbled OCR (1-based indices in the text, 0-based here):
  //   R1 = (R1,1 ≥ … ≥ R1,n), R2 = (R2,1 ≥ … ≥ R2,m).
  //   k: the number of leading elements of R2 tied with its maximum R2,1.
  //   l: the length of the longest prefix (up to min(n, m)) on which R1,i ≤ R2,i.
  //   R1 <ε R2 iff
  //     (8.1) ∀ i ≤ min(k, n): R1,i ≤ R2,i  and  (n < k  or  ∃ i ≤ k: R1,i < R2,i)
  //           — one of the largest ratings gets smaller and none of them grows;
  //     (8.2) (n = l and n < m)  or  ∃ j ≤ l: Σ_{i≤j} (R2,i − R1,i) > ε·j
  //           — the leading ratings decrease on average by more than ε, weighted by position,
  //             or R1 is R2 with some sections vanished and none grown.
  // The prose after the definition ("one of the largest ratings needs to get smaller … the sum
  // of the other ratings needs to decrease at least by an epsilon … weighted by the index of
  // its rating in the rating sequence") is what fixes this reading.
  const size_t n = r1.size(), m = r2.size();
  if (m == 0) return false;  // k needs R2,1; nothing is smaller than a zero rating
  size_t k = 1;
  while (k < m && r2[k] == r2[0]) ++k;

  // (8.1)
  const size_t top = std::min(k, n);
  bool strict = n < k;
  for (size_t i = 0; i < top; ++i) {
    if (r1[i] > r2[i]) return false;
    if (r1[i] < r2[i]) strict = true;
  }
  if (!strict) return false;

  // (8.2)
  const size_t common = std::min(n, m);
  size_t l = 0;
  while (l < common && r1[l] <= r2[l]) ++l;
  if (n == l && n < m) return true;
  double sum = 0;
  for (size_t j = 1; j <= l; ++j) {
    sum += r2[j - 1] - r1[j - 1];
    if (sum > epsilon * static_cast<double>(j)) return true;
  }
  return false;
}

bool smaller(const std::vector<double>& r1, bool zero1, const std::vector<double>& r2, bool zero2, double epsilon) {
  // Section 8.1, function smaller(T1, T2).
  if (zero2) return false;
  return zero1 || epsilon_smaller(r1, r2, epsilon);
}

bool lexicographically_better(const std::vector<double>& r1, const std::vector<double>& r2) {
  const size_t common = std::min(r1.size(), r2.size());
  for (size_t i = 0; i < common; ++i) {
    if (r1[i] < r2[i]) return true;
    if (r1[i] > r2[i]) return false;
  }
  return r1.size() < r2.size();
}

}  // namespace tvplan
