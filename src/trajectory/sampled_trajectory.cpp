#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "trajectory/trajectory.h"

namespace tvplan {

namespace {

/// q(τ) = c0 + c1·τ + c2·τ² + c3·τ³ on [0, h] for one dimension of one interval.
struct Cubic {
  double c0, c1, c2, c3, h;
  double q(double s) const { return c0 + s * (c1 + s * (c2 + s * c3)); }
  double qd(double s) const { return c1 + s * (2 * c2 + 3 * c3 * s); }
  double qdd(double s) const { return 2 * c2 + 6 * c3 * s; }
};

Cubic hermite(double p0, double v0, double p1, double v1, double h) {
  const double c2 = (3 * (p1 - p0) / h - 2 * v0 - v1) / h;
  const double c3 = (2 * (p0 - p1) / h + v0 + v1) / (h * h);
  return {p0, v0, c2, c3, h};
}

class SampledHermiteTrajectory final : public Trajectory {
 public:
  SampledHermiteTrajectory(const SampledTrajectory& s, const Eigen::VectorXd& acc, TrajectoryType type) : type_(type) {
    const size_t n = s.t.size();
    if (n < 2 || s.states.size() != n) throw InputError("a sampled trajectory needs at least two samples with states");
    const int dofs = static_cast<int>(s.states[0].q.size());
    if (acc.size() != dofs) throw InputError("acceleration bound size does not match the trajectory");
    bp_.points.reserve(n);
    for (size_t i = 0; i < n; ++i) {
      if (i > 0 && !(s.t[i] > s.t[i - 1])) throw InputError("sample times must strictly increase");
      if (s.states[i].q.size() != dofs || s.states[i].qd.size() != dofs)
        throw InputError("every sample needs q and qd of the same size");
      bp_.points.push_back({s.states[i].q, s.t[i]});
    }
    // One block per quantity rather than small vectors per interval: a verification builds one
    // of these per run, with thousands of intervals (issue 21 item 2).
    dofs_ = dofs;
    const Eigen::Index sections = static_cast<Eigen::Index>(n - 1);
    cubics_.reserve((n - 1) * static_cast<size_t>(dofs));
    q_min_.resize(dofs, sections);
    q_max_.resize(dofs, sections);
    speeds_.resize(dofs, sections);
    accelerations_.resize(dofs, sections);
    for (size_t i = 0; i + 1 < n; ++i) {
      const double h = s.t[i + 1] - s.t[i];
      const Eigen::Index col = static_cast<Eigen::Index>(i);
      for (int d = 0; d < dofs; ++d) {
        Cubic c = hermite(s.states[i].q[d], s.states[i].qd[d], s.states[i + 1].q[d], s.states[i + 1].qd[d], h);
        cubics_.push_back(c);
        // Extremes of the cubic: the ends and the roots of q̇ inside (0, h).
        double lo = std::min(c.q(0), c.q(h)), hi = std::max(c.q(0), c.q(h));
        double a = 3 * c.c3, b = 2 * c.c2, k = c.c1;
        double roots[2];  // on the stack: this runs for every sample and dimension
        int num_roots = 0;
        if (std::abs(a) > 1e-300) {
          double disc = b * b - 4 * a * k;
          if (disc >= 0) {
            roots[num_roots++] = (-b + std::sqrt(disc)) / (2 * a);
            roots[num_roots++] = (-b - std::sqrt(disc)) / (2 * a);
          }
        } else if (std::abs(b) > 1e-300) {
          roots[num_roots++] = -k / b;
        }
        for (int j = 0; j < num_roots; ++j) {
          const double r = roots[j];
          if (r > 0 && r < h) lo = std::min(lo, c.q(r)), hi = std::max(hi, c.q(r));
        }
        // Speed extremes of the quadratic q̇: the ends and its vertex.
        double vmax = std::max(std::abs(c.qd(0)), std::abs(c.qd(h)));
        if (std::abs(c.c3) > 1e-300) {
          double vertex = -c.c2 / (3 * c.c3);
          if (vertex > 0 && vertex < h) vmax = std::max(vmax, std::abs(c.qd(vertex)));
        }
        const double M = acc[d] + std::max(std::abs(c.qdd(0)), std::abs(c.qdd(h)));
        const double margin = M * h * h / 8;
        q_min_(d, col) = lo - margin;
        q_max_(d, col) = hi + margin;
        speeds_(d, col) = vmax + M * h / 2;
        // The motion keeps |q̈| ≤ acc[d] by assumption; H'' is linear, largest at an end.
        accelerations_(d, col) = std::max(acc[d], std::max(std::abs(c.qdd(0)), std::abs(c.qdd(h))));
      }
    }
  }

  TrajectoryType type() const override { return type_; }
  const BasePointTrajectory& base_points() const override { return bp_; }

  void evaluate(double t, TrajectoryState& state) const override {
    const int i = section_of(t);
    const Cubic* cs = &cubics_[static_cast<size_t>(i) * static_cast<size_t>(dofs_)];
    const double s = std::clamp(t, start_time(), end_time()) - bp_.points[static_cast<size_t>(i)].t;
    const int dofs = dofs_;
    state.q.resize(dofs);
    state.qd.resize(dofs);
    state.qdd.resize(dofs);
    for (int d = 0; d < dofs; ++d) {
      state.q[d] = cs[d].q(s);
      state.qd[d] = cs[d].qd(s);
      state.qdd[d] = cs[d].qdd(s);
    }
  }
  int section_of(double t) const override {
    const auto& p = bp_.points;
    auto it = std::upper_bound(p.begin(), p.end(), t, [](double v, const BasePoint& b) { return v < b.t; });
    int i = static_cast<int>(it - p.begin()) - 1;
    return std::clamp(i, 0, num_sections() - 1);
  }
  SectionBounds section_bounds(int section) const override {
    const Eigen::Index c = column(section);
    return {q_min_.col(c), q_max_.col(c)};
  }
  Eigen::VectorXd section_max_speed(int section) const override { return speeds_.col(column(section)); }
  Eigen::VectorXd section_max_acceleration(int section) const override { return accelerations_.col(column(section)); }
  std::pair<int, int> affected_sections(int k) const override {
    // Moving sample k changes the two cubics that end or start there.
    return {std::max(0, k - 1), std::min(num_sections() - 1, k)};
  }

 private:
  /// The column of `section` in the per-interval blocks (std::out_of_range as vector::at gave).
  Eigen::Index column(int section) const {
    if (section < 0 || section >= num_sections()) throw std::out_of_range("section " + std::to_string(section));
    return section;
  }

  TrajectoryType type_;
  BasePointTrajectory bp_;
  int dofs_ = 0;
  std::vector<Cubic> cubics_;  ///< interval i's cubic of dimension d at i·dofs + d
  /// Dimension × interval: the SectionBounds, the speed and the acceleration bounds.
  Eigen::MatrixXd q_min_, q_max_, speeds_, accelerations_;
};

}  // namespace

std::unique_ptr<Trajectory> make_sampled_trajectory(const SampledTrajectory& samples,
                                                    const Eigen::VectorXd& acceleration_bound, TrajectoryType type) {
  return std::make_unique<SampledHermiteTrajectory>(samples, acceleration_bound, type);
}

}  // namespace tvplan
