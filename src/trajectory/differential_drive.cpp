// tvplan — the exact trajectory of a differential-drive base (differential_drive.h).
#include "trajectory/differential_drive.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace tvplan {

namespace {

/// One rest-to-rest phase along a coordinate s ∈ [0, length]: a modified bang-bang profile
/// (section 5.5: accelerate, cruise, brake) of duration `duration`.
struct Phase {
  double start = 0;         ///< [s] from the section's start
  double duration = 0;      ///< [s]
  double length = 0;        ///< [m | rad] ≥ 0
  double acceleration = 0;  ///< |s̈| while accelerating or braking
  double cruise = 0;        ///< peak |ṡ|
  double ramp = 0;          ///< [s] time spent accelerating (and braking)

  /// The minimal duration under |ṡ| ≤ v, |s̈| ≤ a (a finite, positive).
  static double minimal_duration(double length, double v, double a) {
    if (length <= 0) return 0;
    if (std::isfinite(v) && length >= v * v / a) return length / v + v / a;
    return 2 * std::sqrt(length / a);
  }
  /// The profile of `length` in `duration` with acceleration a: the slowest cruise that
  /// arrives in time, or, if a is too small for the duration, a triangle of the acceleration it needs.
  static Phase shaped(double start, double duration, double length, double a) {
    Phase p;
    p.start = start, p.duration = duration, p.length = length;
    if (length <= 0 || duration <= 0) return p;
    const double disc = a * a * duration * duration - 4 * a * length;
    if (disc >= 0) {
      p.acceleration = a;
      p.cruise = (a * duration - std::sqrt(disc)) / 2;
      p.ramp = p.cruise / a;
    } else {
      p.acceleration = 4 * length / (duration * duration);
      p.ramp = duration / 2;
      p.cruise = p.acceleration * p.ramp;
    }
    return p;
  }
  /// s, ṡ, s̈ at time τ after the section's start.
  std::array<double, 3> at(double tau) const {
    if (length <= 0 || tau <= start) return {0, 0, 0};  // resting before the phase
    if (tau >= start + duration) return {length, 0, 0};  // and after it
    const double u = tau - start;
    const double a = acceleration;
    if (u < ramp) return {a * u * u / 2, a * u, a};
    if (u <= duration - ramp) return {a * ramp * ramp / 2 + cruise * (u - ramp), cruise, 0};
    const double r = duration - u;
    return {length - a * r * r / 2, a * r, -a};
  }
};

/// The motion of the base over one section: turn, drive, turn.
struct SectionMotion {
  double x0 = 0, y0 = 0, heading0 = 0;
  double ux = 0, uy = 0;              ///< unit vector of the segment (0 if it has no length)
  double heading_mid = 0;             ///< heading while driving
  double turn1_sign = 0, turn2_sign = 0;
  Phase turn1, drive, turn2;
  WheelMaxima wheels;
};

class DriveTrajectory final : public Trajectory {
 public:
  DriveTrajectory(std::unique_ptr<Trajectory> inner, const RobotModel& robot)
      : inner_(std::move(inner)), base_(*robot.planar_base), drive_(*base_.differential_drive),
        heading_dof_(robot.dofs[static_cast<size_t>(base_.dof_heading)]) {
    const auto& pts = inner_->base_points().points;
    for (size_t i = 0; i + 1 < pts.size(); ++i) motions_.push_back(motion(pts[i], pts[i + 1]));
  }

  TrajectoryType type() const override { return inner_->type(); }
  const BasePointTrajectory& base_points() const override { return inner_->base_points(); }
  int section_of(double t) const override { return inner_->section_of(t); }

  void evaluate(double t, TrajectoryState& state) const override {
    inner_->evaluate(t, state);
    const int s = section_of(t);
    const double tau = std::clamp(t, start_time(), end_time()) - base_points().points[static_cast<size_t>(s)].t;
    const SectionMotion& m = motions_[static_cast<size_t>(s)];
    const auto [p1, v1, a1] = m.turn1.at(tau);
    const auto [pd, vd, ad] = m.drive.at(tau);
    const auto [p2, v2, a2] = m.turn2.at(tau);
    set(state, base_.dof_x, m.x0 + m.ux * pd, m.ux * vd, m.ux * ad);
    set(state, base_.dof_y, m.y0 + m.uy * pd, m.uy * vd, m.uy * ad);
    set(state, base_.dof_heading, m.heading0 + m.turn1_sign * p1 + m.turn2_sign * p2,
        m.turn1_sign * v1 + m.turn2_sign * v2, m.turn1_sign * a1 + m.turn2_sign * a2);
  }

  SectionBounds section_bounds(int section) const override {
    SectionBounds b = inner_->section_bounds(section);
    const auto& pts = base_points().points;
    const BasePoint& p = pts[static_cast<size_t>(section)];
    const BasePoint& q = pts[static_cast<size_t>(section) + 1];
    for (int d : {base_.dof_x, base_.dof_y}) {  // the straight segment stays in its endpoints' box
      b.q_min[d] = std::min(p.q[d], q.q[d]);
      b.q_max[d] = std::max(p.q[d], q.q[d]);
    }
    const int h = base_.dof_heading;  // each turn is monotone: the extremes are among three values
    const double mid = motions_[static_cast<size_t>(section)].heading_mid;
    b.q_min[h] = std::min({p.q[h], mid, q.q[h]});
    b.q_max[h] = std::max({p.q[h], mid, q.q[h]});
    return b;
  }
  Eigen::VectorXd section_max_speed(int section) const override {
    Eigen::VectorXd v = inner_->section_max_speed(section);
    const SectionMotion& m = motions_[static_cast<size_t>(section)];
    v[base_.dof_x] = std::abs(m.ux) * m.drive.cruise;
    v[base_.dof_y] = std::abs(m.uy) * m.drive.cruise;
    v[base_.dof_heading] = std::max(m.turn1.cruise, m.turn2.cruise);
    return v;
  }
  Eigen::VectorXd section_max_acceleration(int section) const override {
    Eigen::VectorXd a = inner_->section_max_acceleration(section);
    const SectionMotion& m = motions_[static_cast<size_t>(section)];
    a[base_.dof_x] = std::abs(m.ux) * m.drive.acceleration;
    a[base_.dof_y] = std::abs(m.uy) * m.drive.acceleration;
    a[base_.dof_heading] = std::max(m.turn1.acceleration, m.turn2.acceleration);
    return a;
  }
  std::pair<int, int> affected_sections(int base_point) const override {
    const auto [first, last] = inner_->affected_sections(base_point);  // ⊇ k−1..k (clipped)
    return {std::max(0, std::min(first, base_point - 1)), std::min(num_sections() - 1, std::max(last, base_point))};
  }
  std::vector<char> dimensions_alike(int section, const Trajectory& other) const override {
    std::vector<char> alike = inner_->dimensions_alike(section, other);
    const auto* o = dynamic_cast<const DriveTrajectory*>(&other);
    // the base's motion over a section depends on its two base points' times, x, y and heading only
    bool same = o && o->num_sections() > section;
    for (int k = section; same && k <= section + 1; ++k) {
      const BasePoint& a = base_points().points[static_cast<size_t>(k)];
      const BasePoint& b = o->base_points().points[static_cast<size_t>(k)];
      same = a.t == b.t && a.q[base_.dof_x] == b.q[base_.dof_x] && a.q[base_.dof_y] == b.q[base_.dof_y] &&
             a.q[base_.dof_heading] == b.q[base_.dof_heading];
    }
    for (int d : {base_.dof_x, base_.dof_y, base_.dof_heading}) alike[static_cast<size_t>(d)] = same ? 1 : 0;
    return alike;
  }

  const WheelMaxima& wheels(int section) const { return motions_.at(static_cast<size_t>(section)).wheels; }

 private:
  static void set(TrajectoryState& s, int d, double q, double qd, double qdd) {
    s.q[d] = q, s.qd[d] = qd, s.qdd[d] = qdd;
  }

  /// The heading to drive the segment with: the direction φ of the segment or its reverse,
  /// φ + kπ, that needs the least turning |θ_mid − θ₀| + |θ₁ − θ_mid| and keeps the heading's
  /// joint limits (any, if none does); the smallest k on ties, for determinism.
  double drive_heading(double phi, double h0, double h1) const {
    double best = h0, best_cost = kInfinity;
    bool best_inside = false;
    for (int k = -4; k <= 4; ++k) {
      const double h = phi + k * M_PI;
      const bool inside = h >= heading_dof_.lower && h <= heading_dof_.upper;
      const double cost = std::abs(h - h0) + std::abs(h1 - h);
      if ((inside && !best_inside) || (inside == best_inside && cost < best_cost)) best = h, best_cost = cost, best_inside = inside;
    }
    return best;
  }

  SectionMotion motion(const BasePoint& p, const BasePoint& q) const {
    SectionMotion m;
    const int dx = base_.dof_x, dy = base_.dof_y, dh = base_.dof_heading;
    m.x0 = p.q[dx], m.y0 = p.q[dy], m.heading0 = p.q[dh];
    const double ex = q.q[dx] - p.q[dx], ey = q.q[dy] - p.q[dy];
    const double length = std::hypot(ex, ey);
    m.heading_mid = m.heading0;
    if (length > 0) {
      m.ux = ex / length, m.uy = ey / length;
      m.heading_mid = drive_heading(std::atan2(ey, ex), m.heading0, q.q[dh]);
    }
    const double turn1 = m.heading_mid - m.heading0, turn2 = q.q[dh] - m.heading_mid;
    m.turn1_sign = turn1 < 0 ? -1 : 1, m.turn2_sign = turn2 < 0 ? -1 : 1;
    // Bounds of each phase: driving v ≤ min(wheel speed, S+), turning |θ̇|·b/2 ≤ wheel speed.
    const double half = drive_.wheel_separation / 2;
    const double v_drive = std::min(drive_.max_wheel_speed, base_.max_speed);
    const double a_drive = std::min(drive_.max_wheel_acceleration, base_.max_acceleration);
    const double v_turn = std::min({drive_.max_wheel_speed / half, base_.max_turn_rate, heading_dof_.max_velocity});
    const double a_turn = std::min(drive_.max_wheel_acceleration / half, heading_dof_.max_acceleration);
    const double m1 = Phase::minimal_duration(std::abs(turn1), v_turn, a_turn);
    const double md = Phase::minimal_duration(length, v_drive, a_drive);
    const double m2 = Phase::minimal_duration(std::abs(turn2), v_turn, a_turn);
    const double total = m1 + md + m2;
    if (total <= 0) return m;  // the base rests over the section
    const double T = q.t - p.t;
    const double T1 = T * m1 / total, Td = T * md / total;
    m.turn1 = Phase::shaped(0, T1, std::abs(turn1), a_turn);
    m.drive = Phase::shaped(T1, Td, length, a_drive);
    m.turn2 = Phase::shaped(T1 + Td, T - T1 - Td, std::abs(turn2), a_turn);
    // the phases follow one another: wheel speeds are v (driving) or ±θ̇·b/2 (turning)
    m.wheels.speed = std::max({m.drive.cruise, m.turn1.cruise * half, m.turn2.cruise * half});
    m.wheels.acceleration = std::max({m.drive.acceleration, m.turn1.acceleration * half, m.turn2.acceleration * half});
    return m;
  }

  std::unique_ptr<Trajectory> inner_;
  const PlanarBase& base_;
  const PlanarBase::DifferentialDrive& drive_;
  const Dof& heading_dof_;
  std::vector<SectionMotion> motions_;
};

}  // namespace

std::unique_ptr<Trajectory> make_robot_trajectory(TrajectoryType type, const BasePointTrajectory& bp,
                                                  const RobotModel& robot) {
  std::unique_ptr<Trajectory> inner = make_trajectory(type, bp, robot.dofs);
  if (!robot.planar_base || !robot.planar_base->differential_drive) return inner;
  return std::make_unique<DriveTrajectory>(std::move(inner), robot);
}

bool differential_drive_wheel_maxima(const Trajectory& trajectory, int section, WheelMaxima& out) {
  const auto* d = dynamic_cast<const DriveTrajectory*>(&trajectory);
  if (!d) return false;
  out = d->wheels(section);
  return true;
}

}  // namespace tvplan
