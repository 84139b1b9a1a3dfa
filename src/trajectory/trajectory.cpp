// Exact trajectories generated from base points (dissertation chapter 5).
//
// Every trajectory type here is piecewise polynomial of degree ≤ 3 in each configuration
// dimension, so one representation serves all three: a sorted list of pieces, each with its
// own reference time t_ref and coefficients c0..c3 per dimension,
//     q(t) = c0 + c1·τ + c2·τ² + c3·τ³,   τ = t − t_ref.
// Pieces never straddle a base point, so a section (base point s to s+1) is a run of whole
// pieces. Reference times are chosen at base points where possible so the polynomial is
// exact there (q = base point, q̇ = 0 at rest points). Evaluation is a binary search over
// piece start times and one Horner scheme per dimension; nothing is allocated.
//
// Locality: the coefficients of every piece are computed only from the base points that the
// dissertation's construction uses for it, with the same arithmetic whatever the rest of the
// trajectory is. So changing a base point leaves the other sections bit-for-bit identical,
// which is what affected_sections() promises (sections 5.3.3, 5.4.3) and the tests verify.

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include "trajectory/trajectory.h"

namespace tvplan {
namespace {

// Bounds and speeds are padded by this multiple of the polynomial's term magnitudes: Horner
// evaluation of a degree-3 polynomial errs by at most ~6·ε·Σ|c_k||τ|^k, and the rounding of
// τ = t − t_ref adds about ε·|τ·q̇| ≤ 3·ε·Σ|c_k||τ|^k; 64·ε covers both with a wide margin, so
// the bounds hold for the values evaluate() really returns (the collision test relies on it).
constexpr double kRoundingPad = 64 * DBL_EPSILON;

// Bang-bang point-to-point (section 5.4.1): the acceleration phase t_a is "given, for example
// half the section or smaller". tvplan shortens it below half only to respect a velocity
// limit, and never below this fraction of the section (a shorter phase would trade a small
// speed gain for an unbounded acceleration: at 1/10 the acceleration is already 2.8 times
// that of the triangular profile).
constexpr double kMinAccelerationFraction = 0.1;

constexpr int kCoefficients = 4;

/// The pieces of a trajectory under construction, in time order.
struct PieceList {
  int n = 0;                         ///< configuration dimensions
  std::vector<double> begin;         ///< [s] start of each piece
  std::vector<double> ref;           ///< [s] t_ref of each piece
  std::vector<double> coeff;         ///< [piece][dim][c0..c3]
  std::vector<int> section_first;    ///< first piece of each section

  void start_section() { section_first.push_back(static_cast<int>(begin.size())); }

  /// Adds the piece [b, e) with reference time r; c holds n·4 coefficients. Empty pieces
  /// (a cruise or linear phase of zero length) are dropped.
  void add(double b, double e, double r, const std::vector<double>& c) {
    if (!(e > b)) return;
    begin.push_back(b);
    ref.push_back(r);
    coeff.insert(coeff.end(), c.begin(), c.end());
  }
};

inline void set_poly(std::vector<double>& c, int j, double c0, double c1, double c2, double c3) {
  c[j * kCoefficients + 0] = c0;
  c[j * kCoefficients + 1] = c1;
  c[j * kCoefficients + 2] = c2;
  c[j * kCoefficients + 3] = c3;
}

inline double poly_value(const double* c, double tau) { return c[0] + tau * (c[1] + tau * (c[2] + tau * c[3])); }
inline double poly_speed(const double* c, double tau) { return c[1] + tau * (2 * c[2] + tau * 3 * c[3]); }

// ---------------------------------------------------------------------------------------
// Boundary velocities (issue 17): the first and last base points may give a velocity qd (a
// moving goal met with its velocity, a via passed at speed, a start in motion). The
// dissertation's types rest there (section 4.5); each is extended where it is natural, and a
// trajectory whose ends rest is built by the unchanged code, bit for bit.

bool moves(const BasePoint& p) { return p.qd.size() > 0 && !p.qd.isZero(0); }

bool moves_at_ends(const BasePointTrajectory& bp) { return moves(bp.points.front()) || moves(bp.points.back()); }

/// The velocities at the two ends of section s: the first base point's qd on section 0, the
/// last one's on the last section, zero elsewhere (point-to-point types rest at inner points).
struct EndVelocities {
  Eigen::VectorXd a, b;  ///< [rad/s | m/s] per dimension
  bool moving = false;   ///< either is nonzero
};

EndVelocities end_velocities(const BasePointTrajectory& bp, int s) {
  const Eigen::Index n = bp.points.front().q.size();
  EndVelocities v{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  if (s == 0 && moves(bp.points.front())) v.a = bp.points.front().qd, v.moving = true;
  if (s == bp.num_sections() - 1 && moves(bp.points.back())) v.b = bp.points.back().qd, v.moving = true;
  return v;
}

/// Coefficients c2, c3 of the cubic Hermite polynomial q0 + v0·τ + c2·τ² + c3·τ³ that reaches q1
/// with velocity v1 at τ = h (h < 0 expands it about the section's end): with A = q1 − q0 − v0·h
/// and B = v1 − v0, c2 = (3A − B·h)/h², c3 = (B·h − 2A)/h³. For v0 = v1 = 0 these are eq. 5.5.
std::pair<double, double> hermite(double q0, double v0, double q1, double v1, double h) {
  const double A = q1 - q0 - v0 * h, B = v1 - v0;
  return {(3 * A - B * h) / (h * h), (B * h - 2 * A) / (h * h * h)};
}

/// A cubic section with the end tangents v.a, v.b: the Hermite cubic, its first half expanded
/// about the start and its second about the end (as the rest-to-rest cubic, so that both base
/// points and their velocities are hit exactly).
void add_hermite_section(const BasePoint& a, const BasePoint& b, const EndVelocities& v, PieceList& pl) {
  std::vector<double> c(pl.n * kCoefficients, 0.0);
  const double dt = b.t - a.t, mid = a.t + 0.5 * dt;
  for (int j = 0; j < pl.n; ++j) {
    const auto [c2, c3] = hermite(a.q[j], v.a[j], b.q[j], v.b[j], dt);
    set_poly(c, j, a.q[j], v.a[j], c2, c3);
  }
  pl.add(a.t, mid, a.t, c);
  for (int j = 0; j < pl.n; ++j) {
    const auto [c2, c3] = hermite(b.q[j], v.b[j], a.q[j], v.a[j], -dt);
    set_poly(c, j, b.q[j], v.b[j], c2, c3);
  }
  pl.add(mid, b.t, b.t, c);
}

// ---------------------------------------------------------------------------------------
// Cubic point-to-point (section 5.3.1, eqs. 5.4, 5.5): per section and dimension
//   o(τ) = ω_{i-1} + b̌τ² + ǎτ³,  b̌ = 3(ω_i − ω_{i-1})/Δt²,  ǎ = 2(ω_{i-1} − ω_i)/Δt³,
// at rest at both base points. The second half is re-expanded about the end base point,
//   o = ω_i − 3Δω(s/Δt)² − 2Δω(s/Δt)³,  s = t − t_i ≤ 0,
// so both base points are hit exactly and precision is best near them.
void build_cubic(const BasePointTrajectory& bp, PieceList& pl) {
  std::vector<double> c(pl.n * kCoefficients, 0.0);
  for (int s = 0; s < bp.num_sections(); ++s) {
    const BasePoint &a = bp.points[s], &b = bp.points[s + 1];
    const double dt = b.t - a.t, mid = a.t + 0.5 * dt;
    pl.start_section();
    if (const EndVelocities v = end_velocities(bp, s); v.moving) {
      add_hermite_section(a, b, v, pl);
      continue;
    }
    for (int j = 0; j < pl.n; ++j) {
      const double d = b.q[j] - a.q[j];
      set_poly(c, j, a.q[j], 0, 3 * d / (dt * dt), -2 * d / (dt * dt * dt));
    }
    pl.add(a.t, mid, a.t, c);
    for (int j = 0; j < pl.n; ++j) {
      const double d = b.q[j] - a.q[j];
      set_poly(c, j, b.q[j], 0, -3 * d / (dt * dt), -2 * d / (dt * dt * dt));
    }
    pl.add(mid, b.t, b.t, c);
  }
}

// ---------------------------------------------------------------------------------------
// Modified bang-bang point-to-point (section 5.4.1, eqs. 5.7–5.9): acceleration ǎ for t_a,
// cruise at š = ǎ·t_a, deceleration −ǎ for t_a, with ǎ = Δω / (t_a(Δt − t_a)). One t_a per
// section for all dimensions (the text has no dimension index on t_a), so the dimensions
// start and stop together and the section is a straight line in configuration space.

/// The acceleration duration t_a of one section. The text leaves t_a free in (0, Δt/2]; the
/// triangular profile t_a = Δt/2 has the least acceleration, so it is the default. The Dof
/// limits then shape it: the peak speed Δω/(Δt − t_a) stays ≤ v_max when t_a ≤ Δt − Δω/v_max,
/// and the acceleration Δω/(t_a(Δt − t_a)) stays ≤ a_max when t_a(Δt − t_a) ≥ Δω/a_max. When
/// both cannot hold, the acceleration limit wins (it is the one tied to the torques the
/// planner rates, section 6).
double acceleration_duration(double dt, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                             const std::vector<Dof>& dofs) {
  double t_speed = dt;    // largest t_a meeting every velocity limit
  double need = 0;        // max_j Δω_j / a_max_j: t_a(Δt − t_a) must reach it
  for (int j = 0; j < q0.size(); ++j) {
    const double d = std::abs(q1[j] - q0[j]);
    t_speed = std::min(t_speed, dt - d / dofs[j].max_velocity);
    need = std::max(need, d / dofs[j].max_acceleration);
  }
  double t_accel = 0;     // smallest t_a meeting every acceleration limit
  if (need > 0) {
    const double disc = dt * dt - 4 * need;
    // Smaller root of t_a² − Δt·t_a + need = 0, in the cancellation-free form.
    t_accel = disc > 0 ? 2 * need / (dt + std::sqrt(disc)) : 0.5 * dt;
  }
  const double t_a = std::min(0.5 * dt, std::max(t_accel, t_speed));
  return std::max(t_a, kMinAccelerationFraction * dt);
}

/// One rest-to-rest trapezoidal section from a to b with acceleration duration t_a.
void add_trapezoid_section(const BasePoint& a, const BasePoint& b, double t_a, PieceList& pl) {
  std::vector<double> c(pl.n * kCoefficients, 0.0);
  const double dt = b.t - a.t;
  const double b1 = std::min(a.t + t_a, b.t);
  const double b2 = std::min(std::max(b.t - t_a, b1), b.t);
  pl.start_section();
  std::vector<double> acc(pl.n);
  for (int j = 0; j < pl.n; ++j) acc[j] = (b.q[j] - a.q[j]) / (t_a * (dt - t_a));
  for (int j = 0; j < pl.n; ++j) set_poly(c, j, a.q[j], 0, 0.5 * acc[j], 0);
  pl.add(a.t, b1, a.t, c);
  // The cruise line passes through the section's midpoint by symmetry of the profile.
  const double mid = a.t + 0.5 * dt;
  for (int j = 0; j < pl.n; ++j) set_poly(c, j, 0.5 * (a.q[j] + b.q[j]), acc[j] * t_a, 0, 0);
  pl.add(b1, b2, mid, c);
  for (int j = 0; j < pl.n; ++j) set_poly(c, j, b.q[j], 0, -0.5 * acc[j], 0);
  pl.add(b2, b.t, b.t, c);
}

/// A trapezoidal section that starts with velocity v.a and ends with v.b (issue 17): the same
/// t_a as at rest, acceleration (s − v_a)/t_a to the cruise speed s, cruise, and (v_b − s)/t_a
/// to v_b, with s = (Δω − (v_a + v_b)·t_a/2)/(Δt − t_a) so that the section covers Δω.
void add_moving_trapezoid_section(const BasePoint& a, const BasePoint& b, double t_a, const EndVelocities& v,
                                  PieceList& pl) {
  std::vector<double> c(pl.n * kCoefficients, 0.0);
  const double dt = b.t - a.t;
  const double b1 = std::min(a.t + t_a, b.t);
  const double b2 = std::min(std::max(b.t - t_a, b1), b.t);
  pl.start_section();
  std::vector<double> cruise(pl.n);
  for (int j = 0; j < pl.n; ++j) cruise[j] = (b.q[j] - a.q[j] - 0.5 * (v.a[j] + v.b[j]) * t_a) / (dt - t_a);
  for (int j = 0; j < pl.n; ++j) set_poly(c, j, a.q[j], v.a[j], 0.5 * (cruise[j] - v.a[j]) / t_a, 0);
  pl.add(a.t, b1, a.t, c);
  for (int j = 0; j < pl.n; ++j) set_poly(c, j, a.q[j] + 0.5 * (v.a[j] + cruise[j]) * t_a, cruise[j], 0, 0);
  pl.add(b1, b2, a.t + t_a, c);
  for (int j = 0; j < pl.n; ++j) set_poly(c, j, b.q[j], v.b[j], 0.5 * (v.b[j] - cruise[j]) / t_a, 0);
  pl.add(b2, b.t, b.t, c);
}

void build_bang_bang_p2p(const BasePointTrajectory& bp, const std::vector<Dof>& dofs, PieceList& pl) {
  for (int s = 0; s < bp.num_sections(); ++s) {
    const BasePoint &a = bp.points[s], &b = bp.points[s + 1];
    const double t_a = acceleration_duration(b.t - a.t, a.q, b.q, dofs);
    if (const EndVelocities v = end_velocities(bp, s); v.moving)
      add_moving_trapezoid_section(a, b, t_a, v, pl);
    else
      add_trapezoid_section(a, b, t_a, pl);
  }
}

// ---------------------------------------------------------------------------------------
// Modified bang-bang path motion (section 5.4.2, eqs. 5.10–5.12): straight lines with slope
// g through the base points, joined by parabolic blends of half-duration T_k around base
// point k, and rest-to-rest blends at start and goal. In tvplan's indices (section s from
// b_s to b_{s+1}, N base points):
//   T_0 = Δt_0/2,  T_{N-1} = Δt_{N-2}/2,  T_k = min(Δt_{k-1}, Δt_k)/2 otherwise   (eq. 5.11)
//   g_s = Δω_s/Δt_s for inner sections                                            (eq. 5.10)
// The blend around k is the quadratic with f(t_k ∓ T_k) on the lines and f' = g_{k-1}, g_k
// at its ends (eq. 5.12); the text notes the cubic coefficient vanishes:
//   f(τ) = ω_k + (g_k − g_{k-1})T_k/4 + (g_{k-1} + g_k)/2·τ + (g_k − g_{k-1})/(4T_k)·τ².
// Reconstructed (the OCR of eq. 5.10 is garbled for the first and last sections): the start
// blend runs from rest at ω_0 to slope g_0 over T_0 and must land on the line through b_1,
// which gives g_0 = Δω_0/(Δt_0 − T_0/2) = 4/3·Δω_0/Δt_0 — the only value consistent with the
// text's blend end f_0(t_0 + T_0) = (2ω_0 + ω_1)/3 — and likewise at the goal. With only two
// base points the text takes the point-to-point profile with t_a = Δt/2.
//
// The blends are the longest eq. 5.11 allows; they minimise the acceleration, so the Dof
// limits cannot improve them and this type does not use them.
void build_bang_bang_path(const BasePointTrajectory& bp, PieceList& pl) {
  const int N = static_cast<int>(bp.points.size());
  const int m = N - 1;  // sections
  const bool moving = moves_at_ends(bp);
  if (N == 2 && !moving) {
    const BasePoint &a = bp.points[0], &b = bp.points[1];
    add_trapezoid_section(a, b, 0.5 * (b.t - a.t), pl);
    return;
  }
  // Issue 17: with velocities v_0, v_m at the ends, the end blends run from v_0 to the first
  // line's slope and from the last line's slope to v_m; the end lines' slopes keep them joined:
  // g_0 = (Δω_0 − v_0·T_0/2)/(Δt_0 − T_0/2), likewise at the goal (both on one section alone).
  const EndVelocities ends{moving ? end_velocities(bp, 0).a : Eigen::VectorXd(),
                           moving ? end_velocities(bp, m - 1).b : Eigen::VectorXd(), moving};
  auto dt = [&](int s) { return bp.points[s + 1].t - bp.points[s].t; };
  std::vector<double> T(N);
  T[0] = 0.5 * dt(0);
  T[m] = 0.5 * dt(m - 1);
  for (int k = 1; k < m; ++k) T[k] = 0.5 * std::min(dt(k - 1), dt(k));

  // g[s·n + j]: slope of the line of section s.
  const int n = pl.n;
  std::vector<double> g(static_cast<size_t>(m) * n);
  for (int s = 0; s < m; ++s) {
    double span = dt(s);
    if (s == 0) span -= 0.5 * T[0];
    if (s == m - 1) span -= 0.5 * T[m];
    for (int j = 0; j < n; ++j) {
      double rise = bp.points[s + 1].q[j] - bp.points[s].q[j];
      if (moving && s == 0) rise -= 0.5 * ends.a[j] * T[0];
      if (moving && s == m - 1) rise -= 0.5 * ends.b[j] * T[m];
      g[s * n + j] = rise / span;
    }
  }

  // Blend polynomials about each base point, reference time t_k.
  std::vector<std::vector<double>> blend(N, std::vector<double>(n * kCoefficients, 0.0));
  for (int j = 0; j < n; ++j) {
    if (moving) {
      set_poly(blend[0], j, bp.points[0].q[j], ends.a[j], (g[j] - ends.a[j]) / (2 * T[0]), 0);
      set_poly(blend[m], j, bp.points[m].q[j], ends.b[j], (ends.b[j] - g[(m - 1) * n + j]) / (2 * T[m]), 0);
    } else {
      set_poly(blend[0], j, bp.points[0].q[j], 0, g[j] / (2 * T[0]), 0);
      set_poly(blend[m], j, bp.points[m].q[j], 0, -g[(m - 1) * n + j] / (2 * T[m]), 0);
    }
  }
  for (int k = 1; k < m; ++k) {
    for (int j = 0; j < n; ++j) {
      const double g_in = g[(k - 1) * n + j], g_out = g[k * n + j];
      set_poly(blend[k], j, bp.points[k].q[j] + (g_out - g_in) * T[k] / 4, (g_in + g_out) / 2,
               (g_out - g_in) / (4 * T[k]), 0);
    }
  }

  std::vector<double> line(n * kCoefficients, 0.0);
  for (int s = 0; s < m; ++s) {
    const BasePoint &a = bp.points[s], &b = bp.points[s + 1];
    // The line of the first section passes through b_1 (its start blend is not centred on
    // b_0); every other line passes through its start base point (and, inner ones, its end).
    const BasePoint& through = s == 0 ? b : a;
    for (int j = 0; j < n; ++j) set_poly(line, j, through.q[j], g[s * n + j], 0, 0);
    const double b1 = std::min(a.t + T[s], b.t);
    // One section alone has no line: its two blends meet at its middle.
    const double b2 = m == 1 ? b1 : std::min(std::max(b.t - T[s + 1], b1), b.t);
    pl.start_section();
    pl.add(a.t, b1, a.t, blend[s]);
    pl.add(b1, b2, through.t, line);
    pl.add(b2, b.t, b.t, blend[s + 1]);
  }
}

// ---------------------------------------------------------------------------------------

class PiecewiseTrajectory final : public Trajectory {
 public:
  PiecewiseTrajectory(TrajectoryType type, BasePointTrajectory bp, PieceList pl)
      : type_(type), bp_(std::move(bp)), n_(pl.n), begin_(std::move(pl.begin)), ref_(std::move(pl.ref)),
        coeff_(std::move(pl.coeff)), section_first_(std::move(pl.section_first)) {
    section_first_.push_back(static_cast<int>(begin_.size()));
    times_.reserve(bp_.points.size());
    for (const BasePoint& p : bp_.points) times_.push_back(p.t);
    // Every type stays within the per-dimension hull of its base points (monotone point-to-point
    // pieces; path blends tangent to the two segments they join: chapter 5), so evaluate() holds
    // positions to it: that removes only the rounding of the polynomials, which could put a
    // dimension whose base point lies at its limit one ulp beyond it (verify would refuse it).
    hull_lo_ = bp_.points.front().q;
    hull_hi_ = bp_.points.front().q;
    for (const BasePoint& p : bp_.points) {
      hull_lo_ = hull_lo_.cwiseMin(p.q);
      hull_hi_ = hull_hi_.cwiseMax(p.q);
    }
    compute_section_extremes();
    // With a velocity at an end (issue 17) an end piece may leave that hull (overshoot towards
    // the velocity): the hold widens to the pieces' own extremes (unpadded, so it still removes
    // rounding only).
    if (moves_at_ends(bp_)) hull_lo_ = hull_lo_.cwiseMin(reach_lo_), hull_hi_ = hull_hi_.cwiseMax(reach_hi_);
  }

  TrajectoryType type() const override { return type_; }
  const BasePointTrajectory& base_points() const override { return bp_; }

  void evaluate(double t, TrajectoryState& state) const override {
    state.q.resize(n_);
    state.qd.resize(n_);
    state.qdd.resize(n_);
    // At rest before the start and after the goal (section 4.5).
    if (t < times_.front() || t > times_.back()) {
      state.q = t < times_.front() ? bp_.points.front().q : bp_.points.back().q;
      state.qd.setZero();
      state.qdd.setZero();
      return;
    }
    const int p = piece_of(t);
    const double tau = t - ref_[p];
    const double* c = &coeff_[static_cast<size_t>(p) * n_ * kCoefficients];
    for (int j = 0; j < n_; ++j, c += kCoefficients) {
      state.q[j] = std::clamp(poly_value(c, tau), hull_lo_[j], hull_hi_[j]);
      state.qd[j] = poly_speed(c, tau);
      state.qdd[j] = 2 * c[2] + 6 * c[3] * tau;
    }
  }

  int section_of(double t) const override {
    const int i = static_cast<int>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()) - 1;
    return std::clamp(i, 0, num_sections() - 1);
  }

  SectionBounds section_bounds(int section) const override {
    check_section(section, "section_bounds");
    return bounds_[section];
  }

  Eigen::VectorXd section_max_speed(int section) const override {
    check_section(section, "section_max_speed");
    return max_speed_[section];
  }

  Eigen::VectorXd section_max_acceleration(int section) const override {
    check_section(section, "section_max_acceleration");
    return max_acceleration_[section];
  }

  std::pair<int, int> affected_sections(int base_point) const override {
    const int N = static_cast<int>(bp_.points.size());
    if (base_point < 0 || base_point >= N)
      throw InputError("affected_sections: base point " + std::to_string(base_point) + " outside [0, " +
                       std::to_string(N - 1) + "]");
    // Point-to-point types: a section depends on its two base points only (sections 5.3.3,
    // 5.4.3). Path motion: base point k sets the slopes of sections k-1 and k, hence the
    // blends at k-1, k, k+1 (whose T also depends on the times of k's neighbours), and the
    // blends at k-1 and k+1 reach into sections k-2 and k+1 (section 5.4.3, Figure 5.16).
    const int reach_before = type_ == TrajectoryType::BangBangPath ? 2 : 1;
    const int reach_after = type_ == TrajectoryType::BangBangPath ? 1 : 0;
    return {std::max(0, base_point - reach_before), std::min(num_sections() - 1, base_point + reach_after)};
  }

  /// The starts of the pieces in (t_a, t_b] (pieces of degree ≤ 3: q̈ is continuous within one).
  void switching_times(double t_a, double t_b, std::vector<double>& out) const override {
    out.clear();
    for (auto it = std::upper_bound(begin_.begin(), begin_.end(), t_a); it != begin_.end() && *it <= t_b; ++it)
      out.push_back(*it);
  }

  std::vector<char> dimensions_alike(int section, const Trajectory& other) const override {
    check_section(section, "dimensions_alike");
    std::vector<char> alike(static_cast<size_t>(n_), 0);
    const auto* o = dynamic_cast<const PiecewiseTrajectory*>(&other);
    if (!o || o->n_ != n_ || section >= o->num_sections()) return alike;
    // evaluate(t) reads the piece whose start is the last ≤ t: over [t_i, t_{i+1}) the pieces
    // of the section, and at t_{i+1} the next section's first piece (the last section's own
    // last piece at the goal). Alike = the section's pieces start, refer and end at the same
    // times with the same coefficients, and the next piece gives the same q and q̇ at t_{i+1}.
    const int first = section_first_[section], last = section_first_[section + 1];
    const int o_first = o->section_first_[section], o_last = o->section_first_[section + 1];
    if (last - first != o_last - o_first || times_[section] != o->times_[section] ||
        times_[section + 1] != o->times_[section + 1])
      return alike;
    for (int k = 0; k < last - first; ++k) {
      const int p = first + k, q = o_first + k;
      if (begin_[p] != o->begin_[q] || ref_[p] != o->ref_[q] || piece_end(p) != o->piece_end(q)) return alike;
    }
    const bool has_next = last < static_cast<int>(begin_.size());
    if (has_next != (o_last < static_cast<int>(o->begin_.size()))) return alike;
    // At τ = 0 q = c0 and q̇ = c1 exactly, whatever the other coefficients.
    const bool next_at_ref = has_next && ref_[last] == times_[section + 1] && o->ref_[o_last] == times_[section + 1];
    if (has_next && !next_at_ref && (begin_[last] != o->begin_[o_last] || ref_[last] != o->ref_[o_last])) return alike;
    auto coefficients = [](const PiecewiseTrajectory& t, int piece, int j) {
      return &t.coeff_[(static_cast<size_t>(piece) * t.n_ + j) * kCoefficients];
    };
    for (int j = 0; j < n_; ++j) {
      bool same = true;
      for (int k = 0; k < last - first && same; ++k)
        same = std::equal(coefficients(*this, first + k, j), coefficients(*this, first + k, j) + kCoefficients,
                          coefficients(*o, o_first + k, j));
      if (same && has_next)
        same = std::equal(coefficients(*this, last, j), coefficients(*this, last, j) + (next_at_ref ? 2 : kCoefficients),
                          coefficients(*o, o_last, j));
      alike[static_cast<size_t>(j)] = same;
    }
    return alike;
  }

 private:
  int piece_of(double t) const {
    const int p = static_cast<int>(std::upper_bound(begin_.begin(), begin_.end(), t) - begin_.begin()) - 1;
    return std::clamp(p, 0, static_cast<int>(begin_.size()) - 1);
  }

  double piece_end(int p) const {
    return p + 1 < static_cast<int>(begin_.size()) ? begin_[p + 1] : times_.back();
  }

  void check_section(int section, const char* what) const {
    if (section < 0 || section >= num_sections())
      throw InputError(std::string(what) + ": section " + std::to_string(section) + " outside [0, " +
                       std::to_string(num_sections() - 1) + "]");
  }

  // Exact extremes of q, |q̇| and |q̈| on each piece (at its ends and where the derivative of
  // the quantity vanishes), padded for rounding (kRoundingPad), combined per section.
  void compute_section_extremes() {
    const int m = num_sections();
    bounds_.assign(m, SectionBounds{Eigen::VectorXd::Constant(n_, kInfinity), Eigen::VectorXd::Constant(n_, -kInfinity)});
    max_speed_.assign(m, Eigen::VectorXd::Zero(n_));
    max_acceleration_.assign(m, Eigen::VectorXd::Zero(n_));
    reach_lo_ = Eigen::VectorXd::Constant(n_, kInfinity);
    reach_hi_ = Eigen::VectorXd::Constant(n_, -kInfinity);
    for (int s = 0; s < m; ++s) {
      SectionBounds& sb = bounds_[s];
      Eigen::VectorXd& vmax = max_speed_[s];
      Eigen::VectorXd& amax = max_acceleration_[s];
      for (int p = section_first_[s]; p < section_first_[s + 1]; ++p) {
        const double lo = begin_[p] - ref_[p], hi = piece_end(p) - ref_[p];
        const double tau_max = std::max(std::abs(lo), std::abs(hi));
        const double* c = &coeff_[static_cast<size_t>(p) * n_ * kCoefficients];
        for (int j = 0; j < n_; ++j, c += kCoefficients) {
          double taus[4] = {lo, hi, lo, lo};
          int count = 2;
          // Stationary points of q: roots of 3c3·τ² + 2c2·τ + c1.
          if (c[3] != 0) {
            const double A = 3 * c[3], B = 2 * c[2], C = c[1], disc = B * B - 4 * A * C;
            if (disc >= 0) {
              const double r = -0.5 * (B + std::copysign(std::sqrt(disc), B));
              if (r != 0) taus[count++] = C / r;
              taus[count++] = r != 0 ? r / A : 0.0;
            }
          } else if (c[2] != 0) {
            taus[count++] = -c[1] / (2 * c[2]);
          }
          const double scale = std::abs(c[0]) + tau_max * (std::abs(c[1]) + tau_max * (std::abs(c[2]) + tau_max * std::abs(c[3])));
          const double pad = kRoundingPad * scale;
          for (int i = 0; i < count; ++i) {
            const double tau = std::clamp(taus[i], lo, hi);
            const double q = poly_value(c, tau);
            reach_lo_[j] = std::min(reach_lo_[j], q);
            reach_hi_[j] = std::max(reach_hi_[j], q);
            sb.q_min[j] = std::min(sb.q_min[j], q - pad);
            sb.q_max[j] = std::max(sb.q_max[j], q + pad);
          }
          // |q̇| is largest at a piece end or at the vertex of q̇ (cubic pieces only).
          double v = std::max(std::abs(poly_speed(c, lo)), std::abs(poly_speed(c, hi)));
          if (c[3] != 0) v = std::max(v, std::abs(poly_speed(c, std::clamp(-c[2] / (3 * c[3]), lo, hi))));
          const double vscale = std::abs(c[1]) + tau_max * (2 * std::abs(c[2]) + tau_max * 3 * std::abs(c[3]));
          vmax[j] = std::max(vmax[j], v + kRoundingPad * vscale);
          // q̈ = 2c2 + 6c3·τ is linear in τ: |q̈| is largest at a piece end.
          const double a = std::max(std::abs(2 * c[2] + 6 * c[3] * lo), std::abs(2 * c[2] + 6 * c[3] * hi));
          amax[j] = std::max(amax[j], a + kRoundingPad * (2 * std::abs(c[2]) + 6 * std::abs(c[3]) * tau_max));
        }
      }
    }
  }

  TrajectoryType type_;
  BasePointTrajectory bp_;
  int n_;
  std::vector<double> begin_;           ///< [s] piece start times, increasing
  std::vector<double> ref_;             ///< [s] piece reference times
  std::vector<double> coeff_;           ///< [piece][dim][c0..c3]
  std::vector<int> section_first_;      ///< first piece of each section, plus a sentinel
  std::vector<double> times_;           ///< [s] base point times
  Eigen::VectorXd hull_lo_, hull_hi_;   ///< per dimension, the least and greatest base point value
  Eigen::VectorXd reach_lo_, reach_hi_; ///< per dimension, the pieces' least and greatest value (unpadded)
  std::vector<SectionBounds> bounds_;   ///< per section
  std::vector<Eigen::VectorXd> max_speed_;
  std::vector<Eigen::VectorXd> max_acceleration_;
};

void validate(const BasePointTrajectory& bp, const std::vector<Dof>& dofs) {
  const int N = static_cast<int>(bp.points.size());
  if (N < 2)
    throw InputError("a trajectory needs at least two base points (start and goal), got " + std::to_string(N));
  const Eigen::Index n = bp.points.front().q.size();
  if (static_cast<Eigen::Index>(dofs.size()) != n)
    throw InputError("base points have " + std::to_string(n) + " configuration values but the robot has " +
                     std::to_string(dofs.size()) + " degrees of freedom");
  for (int i = 0; i < N; ++i) {
    const BasePoint& p = bp.points[i];
    if (p.q.size() != n)
      throw InputError("base point " + std::to_string(i) + " has " + std::to_string(p.q.size()) +
                       " configuration values, base point 0 has " + std::to_string(n));
    if (!std::isfinite(p.t) || !p.q.allFinite())
      throw InputError("base point " + std::to_string(i) + ": time and configuration must be finite");
    if (p.qd.size() != 0 && (p.qd.size() != n || !p.qd.allFinite()))
      throw InputError("base point " + std::to_string(i) + ": its velocity must be finite, one value per dimension");
    if (i > 0 && !(p.t > bp.points[i - 1].t))
      throw InputError("base point " + std::to_string(i) + ": time " + std::to_string(p.t) +
                       " s is not after the previous base point's " + std::to_string(bp.points[i - 1].t) + " s");
  }
  for (size_t j = 0; j < dofs.size(); ++j) {
    if (!(dofs[j].max_velocity > 0) || !(dofs[j].max_acceleration > 0))
      throw InputError("degree of freedom " + std::to_string(j) + " (" + dofs[j].name +
                       "): velocity and acceleration limits must be positive");
  }
}

}  // namespace

std::unique_ptr<Trajectory> make_trajectory(TrajectoryType type, const BasePointTrajectory& base_points,
                                            const std::vector<Dof>& dofs) {
  validate(base_points, dofs);
  PieceList pl;
  pl.n = static_cast<int>(base_points.points.front().q.size());
  switch (type) {
    case TrajectoryType::CubicPointToPoint: build_cubic(base_points, pl); break;
    case TrajectoryType::BangBangPointToPoint: build_bang_bang_p2p(base_points, dofs, pl); break;
    case TrajectoryType::BangBangPath: build_bang_bang_path(base_points, pl); break;
    default: throw InputError("unknown trajectory type " + std::to_string(static_cast<int>(type)));
  }
  return std::make_unique<PiecewiseTrajectory>(type, base_points, std::move(pl));
}

}  // namespace tvplan
