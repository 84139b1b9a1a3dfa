// DKP's spline (seed 002, III-B "A spline as trajectory solution"): the subtrajectories one
// after another, as an exact Trajectory of every configuration dimension.
#include <algorithm>
#include <cmath>

#include "dkp/dkp.h"

namespace tvplan {

namespace {

class DkpTrajectory final : public Trajectory {
 public:
  DkpTrajectory(const Task& task, const PlanarRobot& planar, std::vector<QuadraticPiece> pieces)
      : pieces_(std::move(pieces)), dx_(planar.dof_x), dy_(planar.dof_y), hold_(task.q_start) {
    if (pieces_.empty()) throw InputError("DKP trajectory: no subtrajectory");
    for (size_t i = 0; i < pieces_.size(); ++i) {
      const QuadraticPiece& p = pieces_[i];
      if (!(p.duration > 0)) throw InputError("DKP trajectory: subtrajectory " + std::to_string(i) + " has no duration");
      bp_.points.push_back({at(p, 0), p.t0});
    }
    const QuadraticPiece& last = pieces_.back();
    bp_.points.push_back({at(last, last.duration), last.t0 + last.duration});
  }
  /// A label only (nothing rates by it): DKP's pieces have constant accelerations, as the
  /// phases of a bang-bang motion do.
  TrajectoryType type() const override { return TrajectoryType::BangBangPointToPoint; }
  const BasePointTrajectory& base_points() const override { return bp_; }
  void evaluate(double t, TrajectoryState& state) const override {
    const int s = section_of(t);
    const QuadraticPiece& p = pieces_[static_cast<size_t>(s)];
    const bool inside = t >= start_time() && t <= end_time();
    const double tau = std::clamp(t - p.t0, 0.0, p.duration);
    state.q = hold_;
    state.qd = Eigen::VectorXd::Zero(hold_.size());
    state.qdd = Eigen::VectorXd::Zero(hold_.size());
    const Eigen::Vector2d x = p.position(tau), v = inside ? p.velocity(tau) : Eigen::Vector2d::Zero();
    const Eigen::Vector2d a = inside ? p.a : Eigen::Vector2d::Zero();
    state.q[dx_] = x.x(), state.q[dy_] = x.y();
    state.qd[dx_] = v.x(), state.qd[dy_] = v.y();
    state.qdd[dx_] = a.x(), state.qdd[dy_] = a.y();
  }
  int section_of(double t) const override {
    auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                               [](double x, const QuadraticPiece& p) { return x < p.t0; });
    const int s = static_cast<int>(it - pieces_.begin()) - 1;
    return std::clamp(s, 0, static_cast<int>(pieces_.size()) - 1);
  }
  SectionBounds section_bounds(int section) const override {
    const QuadraticPiece& p = pieces_[static_cast<size_t>(section)];
    SectionBounds b{hold_, hold_};
    for (int i = 0; i < 2; ++i) {
      const int d = i == 0 ? dx_ : dy_;
      const auto [lo, hi] = p.extent(i);
      // Rounding of the evaluation is far below this margin [m].
      b.q_min[d] = lo - 1e-12 * (1 + std::abs(lo)), b.q_max[d] = hi + 1e-12 * (1 + std::abs(hi));
    }
    return b;
  }
  Eigen::VectorXd section_max_speed(int section) const override {
    const QuadraticPiece& p = pieces_[static_cast<size_t>(section)];
    Eigen::VectorXd v = Eigen::VectorXd::Zero(hold_.size());
    const Eigen::Vector2d m = p.v0.cwiseAbs().cwiseMax(p.velocity(p.duration).cwiseAbs());  // linear in τ
    v[dx_] = m.x() * (1 + 1e-12), v[dy_] = m.y() * (1 + 1e-12);
    return v;
  }
  Eigen::VectorXd section_max_acceleration(int section) const override {
    const QuadraticPiece& p = pieces_[static_cast<size_t>(section)];
    Eigen::VectorXd a = Eigen::VectorXd::Zero(hold_.size());
    a[dx_] = std::abs(p.a.x()), a[dy_] = std::abs(p.a.y());
    return a;
  }
  std::pair<int, int> affected_sections(int k) const override {
    return {std::max(0, k - 1), std::min(k, num_sections() - 1)};
  }

 private:
  Eigen::VectorXd at(const QuadraticPiece& p, double tau) const {
    Eigen::VectorXd q = hold_;
    const Eigen::Vector2d x = p.position(tau);
    q[dx_] = x.x(), q[dy_] = x.y();
    return q;
  }

  std::vector<QuadraticPiece> pieces_;
  int dx_, dy_;
  Eigen::VectorXd hold_;
  BasePointTrajectory bp_;
};

}  // namespace

std::unique_ptr<Trajectory> make_dkp_trajectory(const RobotModel& robot, const Task& task, const PlanarRobot& planar,
                                                const std::vector<QuadraticPiece>& pieces) {
  (void)robot;
  return std::make_unique<DkpTrajectory>(task, planar, pieces);
}

}  // namespace tvplan
