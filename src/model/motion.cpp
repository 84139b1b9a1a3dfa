// tvplan — how obstacles move (section 4.2): the pose o_i(t) = (x, y, z, yaw, pitch, roll) of
// each obstacle as a known function of time, and its maximum speed vector σ (translational
// speed of the obstacle frame's origin, angular speed), which the exact dynamic collision test
// (section 7.3) relies on.
//
// Every motion object is immutable after construction and safe to call from several threads
// (ObstacleMotion's contract). muparser's Parser is not: it evaluates through a pointer to a
// variable it does not own and keeps evaluation stacks inside. FormulaMotion therefore holds a
// small pool of independent parsers, each with its own `t` and its own mutex; a call takes the
// first free one (try_lock, starting from a slot picked by the calling thread's id) and only
// waits when every parser is busy. Each parser evaluates all six coordinates as one
// comma-separated expression (muparser's multiple return values): one bytecode run per pose.
#include <algorithm>
#include <functional>
#include <cmath>
#include <mutex>
#include <thread>

#include <muParser.h>

#include "model/build.h"

namespace tvplan {
namespace {

const char* const kCoordinateNames[6] = {"x", "y", "z", "yaw", "pitch", "roll"};

/// t mapped into [0, period) for period > 0 (unchanged otherwise). fmod keeps the sign of t,
/// so negative times are shifted up by one period to repeat the motion backwards too.
double wrap_time(double t, double period) {
  if (!(period > 0)) return t;
  double r = std::fmod(t, period);
  if (r < 0) r += period;
  return r;
}

PoseCoordinates coordinates_from(const double* v) {
  PoseCoordinates c;
  c.x = v[0];
  c.y = v[1];
  c.z = v[2];
  c.yaw = v[3];
  c.pitch = v[4];
  c.roll = v[5];
  return c;
}

/// Poses equal up to 1e-6 (metres relative to the pose's distance from the origin, and in the
/// rotation matrix): a periodic motion given with a rounded period (2π written as 6.283185)
/// must still be accepted; a jump that small is far below any precision p the planner uses.
bool same_pose(const Pose& a, const Pose& b, double length_scale) {
  return (a.translation() - b.translation()).norm() <= 1e-6 * std::max(1.0, length_scale) &&
         (a.linear() - b.linear()).norm() <= 1e-6;
}

class StaticMotion final : public ObstacleMotion {
 public:
  explicit StaticMotion(const Pose& X) : X_(X) {}
  Pose pose(double) const override { return X_; }
  bool is_static() const override { return true; }

 private:
  Pose X_;
};

// ---- formulas -------------------------------------------------------------------------------

/// True if the formula contains muparser's assignment operator (a lone '='): a formula is a
/// function of t, and "t = 3" would silently change the variable it reads.
bool has_assignment(const std::string& f) {
  for (size_t i = 0; i < f.size(); ++i) {
    if (f[i] != '=') continue;
    const char before = i > 0 ? f[i - 1] : ' ';
    const char after = i + 1 < f.size() ? f[i + 1] : ' ';
    if (after == '=') {
      ++i;  // "=="
      continue;
    }
    if (before != '<' && before != '>' && before != '!') return true;
  }
  return false;
}

void define_names(mu::Parser& p, double* t) {
  p.DefineConst("pi", M_PI);
  p.DefineVar("t", t);
  define_formula_functions(p);
}

double floored_mod(double x, double y) { return x - y * std::floor(x / y); }
double floor_of(double x) { return std::floor(x); }
double ceil_of(double x) { return std::ceil(x); }
double clamp_of(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }
double step_of(double x) { return x < 0 ? 0.0 : 1.0; }

/// A motion shifted in time: the copies of a stream of parts.
class DelayedMotion final : public ObstacleMotion {
 public:
  DelayedMotion(std::shared_ptr<const ObstacleMotion> motion, double delay) : motion_(std::move(motion)), delay_(delay) {}
  Pose pose(double t) const override { return motion_->pose(t - delay_); }
  bool is_static() const override { return motion_->is_static(); }

 private:
  std::shared_ptr<const ObstacleMotion> motion_;
  double delay_;
};

class FormulaMotion final : public ObstacleMotion {
 public:
  FormulaMotion(const std::array<std::string, 6>& formulas, double length_unit, double angle_unit, double period,
                const std::string& file, int line)
      : period_(period) {
    if (!(length_unit > 0) || !(angle_unit > 0) || !std::isfinite(length_unit) || !std::isfinite(angle_unit))
      throw InputError(file, line, "obstacle motion: units must be positive");
    if (std::isnan(period) || period < 0 || std::isinf(period))
      throw InputError(file, line, "obstacle motion: period must be a finite non-negative number of seconds");
    for (int k = 0; k < 6; ++k) scale_[k] = k < 3 ? length_unit : angle_unit;

    // Check each coordinate on its own so that messages name it.
    std::string joined;
    for (int k = 0; k < 6; ++k) {
      std::string f = formulas[k];
      if (f.find_first_not_of(" \t\r\n") == std::string::npos) f = "0";  // an omitted coordinate stays 0
      const std::string who = std::string("formula for '") + kCoordinateNames[k] + "' (\"" + formulas[k] + "\")";
      if (has_assignment(f)) throw InputError(file, line, "obstacle motion: " + who + " contains an assignment '='");
      double t = 0;
      mu::Parser p;
      define_names(p, &t);
      try {
        p.SetExpr(f);
        // GetUsedVar parses with undefined names allowed and lists every variable the formula
        // reads, so unknown names can be reported by name rather than as a syntax error.
        for (const auto& used : p.GetUsedVar())
          if (used.first != "t")
            throw InputError(file, line, "obstacle motion: " + who + " uses unknown name '" + used.first + "' (only t and pi are defined)");
        int n = 0;
        p.Eval(n);
        if (n != 1) throw InputError(file, line, "obstacle motion: " + who + " must be one expression, not a list");
      } catch (const mu::Parser::exception_type& e) {
        throw InputError(file, line, "obstacle motion: " + who + " does not parse: " + e.GetMsg());
      }
      if (!joined.empty()) joined += ",";
      joined += "(" + f + ")";
    }

    const unsigned hc = std::thread::hardware_concurrency();
    const int slots = static_cast<int>(std::clamp(hc == 0 ? 2u : hc, 1u, 8u));
    for (int i = 0; i < slots; ++i) {
      auto s = std::make_unique<Slot>();
      define_names(s->parser, &s->t);
      s->parser.SetExpr(joined);
      int n = 0;
      s->parser.Eval(n);  // compiles to bytecode now, not in the first (possibly concurrent) call
      slots_.push_back(std::move(s));
    }

    // A pose that is not finite at t = 0 (e.g. "1/t") is bad input, not a planning outcome.
    const Pose X0 = raw_pose(0);
    if (!X0.matrix().allFinite()) throw InputError(file, line, "obstacle motion: the formulas give a non-finite pose at t = 0");
    // A periodic motion must return to its start pose, else it jumps at every period
    // (unbounded speed, no σ can hold).
    if (period_ > 0) {
      const Pose Xp = raw_pose(period_);
      if (!Xp.matrix().allFinite() || !same_pose(X0, Xp, X0.translation().norm()))
        throw InputError(file, line, "obstacle motion: periodic motion does not return to its pose at t = 0 when t = period (" +
                                         std::to_string(period_) + " s)");
    }
    static_ = true;
    for (int k = 0; k < 6 && static_; ++k) {
      const std::string& f = formulas[k];
      try {
        mu::Parser p;
        double t = 0;
        define_names(p, &t);
        p.SetExpr(f.find_first_not_of(" \t\r\n") == std::string::npos ? "0" : f);
        static_ = p.GetUsedVar().empty();
      } catch (const mu::Parser::exception_type&) {
        static_ = false;
      }
    }
  }

  Pose pose(double t) const override { return raw_pose(wrap_time(t, period_)); }
  bool is_static() const override { return static_; }

 private:
  struct Slot {
    std::mutex mutex;
    double t = 0;
    mu::Parser parser;
  };

  Pose raw_pose(double t) const {
    const int n = static_cast<int>(slots_.size());
    // Start from a slot chosen by the calling thread's id: a thread keeps finding "its" slot
    // free, and no shared counter has to be written (which would bounce between cores).
    const int start = static_cast<int>(std::hash<std::thread::id>()(std::this_thread::get_id()) % static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      Slot& s = *slots_[(start + i) % n];
      std::unique_lock<std::mutex> lock(s.mutex, std::try_to_lock);
      if (lock.owns_lock()) return evaluate(s, t);
    }
    Slot& s = *slots_[start];
    std::lock_guard<std::mutex> lock(s.mutex);
    return evaluate(s, t);
  }

  /// Evaluates the six coordinates with the slot's parser; the caller holds the slot's mutex.
  Pose evaluate(Slot& s, double t) const {
    s.t = t;
    int n = 0;
    const double* v = s.parser.Eval(n);
    double c[6];
    for (int k = 0; k < 6; ++k) c[k] = v[k] * scale_[k];
    return to_pose(coordinates_from(c));
  }

  double period_;
  double scale_[6];
  bool static_ = false;
  std::vector<std::unique_ptr<Slot>> slots_;
};

// ---- keyframes ------------------------------------------------------------------------------

double coordinate(const PoseCoordinates& c, int k) {
  const double v[6] = {c.x, c.y, c.z, c.yaw, c.pitch, c.roll};
  return v[k];
}

class KeyframeMotion final : public ObstacleMotion {
 public:
  KeyframeMotion(std::vector<Keyframe> keyframes, double period) : keys_(std::move(keyframes)), period_(period) {
    if (keys_.empty()) throw InputError("keyframe motion: no keyframes");
    if (std::isnan(period) || period < 0 || std::isinf(period))
      throw InputError("keyframe motion: period must be a finite non-negative number of seconds");
    for (size_t i = 0; i < keys_.size(); ++i) {
      const double v[7] = {keys_[i].t, keys_[i].pose.x, keys_[i].pose.y, keys_[i].pose.z, keys_[i].pose.yaw, keys_[i].pose.pitch, keys_[i].pose.roll};
      for (double x : v)
        if (!std::isfinite(x)) throw InputError("keyframe motion: keyframe " + std::to_string(i) + " is not finite");
      if (i > 0 && !(keys_[i].t > keys_[i - 1].t))
        throw InputError("keyframe motion: keyframe times must increase strictly (keyframe " + std::to_string(i) + " at " +
                         std::to_string(keys_[i].t) + " s)");
    }
    if (period_ > 0) {
      if (keys_.front().t < 0 || keys_.back().t > period_)
        throw InputError("keyframe motion: with period " + std::to_string(period_) + " s every keyframe must lie in [0, period]");
      // Held first pose on [0, t_first], held last pose on [t_last, period]: they meet at the
      // period boundary, so they must agree or the obstacle would jump.
      const Pose a = to_pose(keys_.front().pose), b = to_pose(keys_.back().pose);
      if (!same_pose(a, b, a.translation().norm()))
        throw InputError("keyframe motion: a periodic motion must end in the pose it starts in (else it jumps each period)");
    }
    static_ = true;
    for (const Keyframe& k : keys_)
      for (int c = 0; c < 6; ++c)
        if (coordinate(k.pose, c) != coordinate(keys_.front().pose, c)) static_ = false;
  }

  Pose pose(double t) const override {
    t = wrap_time(t, period_);
    if (t <= keys_.front().t) return to_pose(keys_.front().pose);
    if (t >= keys_.back().t) return to_pose(keys_.back().pose);
    // The piece [t_i, t_{i+1}] holding t: binary search over the keyframe times.
    const auto it = std::upper_bound(keys_.begin(), keys_.end(), t, [](double x, const Keyframe& k) { return x < k.t; });
    const Keyframe& b = *it;
    const Keyframe& a = *(it - 1);
    const double s = (t - a.t) / (b.t - a.t);
    double c[6];
    for (int k = 0; k < 6; ++k) c[k] = (1 - s) * coordinate(a.pose, k) + s * coordinate(b.pose, k);
    return to_pose(coordinates_from(c));
  }
  bool is_static() const override { return static_; }

 private:
  std::vector<Keyframe> keys_;
  double period_;
  bool static_ = false;
};

/// The smallest and largest value of sin on [lo, hi].
std::pair<double, double> sin_range(double lo, double hi) {
  double mn = std::min(std::sin(lo), std::sin(hi)), mx = std::max(std::sin(lo), std::sin(hi));
  // Maxima at π/2 + 2kπ, minima at −π/2 + 2kπ.
  if (std::ceil((lo - M_PI / 2) / (2 * M_PI)) <= std::floor((hi - M_PI / 2) / (2 * M_PI))) mx = 1;
  if (std::ceil((lo + M_PI / 2) / (2 * M_PI)) <= std::floor((hi + M_PI / 2) / (2 * M_PI))) mn = -1;
  return {mn, mx};
}

}  // namespace

void define_formula_functions(mu::ParserBase& parser) {
  parser.DefineFun("mod", floored_mod, true);
  parser.DefineFun("floor", floor_of, true);
  parser.DefineFun("ceil", ceil_of, true);
  parser.DefineFun("clamp", clamp_of, true);
  parser.DefineFun("step", step_of, true);
}

std::shared_ptr<const ObstacleMotion> make_delayed_motion(std::shared_ptr<const ObstacleMotion> motion, double delay) {
  if (!motion) throw InputError("make_delayed_motion: no motion");
  if (!std::isfinite(delay)) throw InputError("make_delayed_motion: the delay must be finite");
  return std::make_shared<DelayedMotion>(std::move(motion), delay);
}

std::shared_ptr<const ObstacleMotion> make_static_motion(const Pose& X_WO) { return std::make_shared<StaticMotion>(X_WO); }

std::shared_ptr<const ObstacleMotion> make_formula_motion(const std::array<std::string, 6>& formulas, double length_unit,
                                                          double angle_unit, double period, const std::string& file, int line) {
  return std::make_shared<FormulaMotion>(formulas, length_unit, angle_unit, period, file, line);
}

std::shared_ptr<const ObstacleMotion> make_keyframe_motion(std::vector<Keyframe> keyframes, double period) {
  return std::make_shared<KeyframeMotion>(std::move(keyframes), period);
}

// Within one piece the coordinates change at constant rates: the origin moves on a straight line
// at |Δp|/Δt, exactly. The angular velocity of R = Rz(ψ)·Ry(θ)·Rx(φ) is
//   ω = ψ̇·e_z + θ̇·Rz(ψ)e_y + φ̇·Rz(ψ)Ry(θ)e_x,
// and since e_z ⟂ Rz(ψ)e_y, Rz(ψ)e_y ⟂ Rz(ψ)Ry(θ)e_x and e_z·Rz(ψ)Ry(θ)e_x = −sin θ,
//   ‖ω‖² = ψ̇² + θ̇² + φ̇² − 2·ψ̇·φ̇·sin θ.
// Only θ varies (linearly) within the piece, so the maximum is taken where sin θ is smallest
// (ψ̇φ̇ > 0) or largest (ψ̇φ̇ < 0) over the piece's pitch interval — computed exactly, which is
// tighter than the simple sound bound |ψ̇| + |θ̇| + |φ̇|. Held phases (before the first, after
// the last keyframe) have zero speed; periodic wrap-around is continuous by construction.
MaxSpeed keyframe_max_speed(const std::vector<Keyframe>& keyframes) {
  MaxSpeed s;
  for (size_t i = 0; i + 1 < keyframes.size(); ++i) {
    const Keyframe& a = keyframes[i];
    const Keyframe& b = keyframes[i + 1];
    const double dt = b.t - a.t;
    if (!(dt > 0)) throw InputError("keyframe_max_speed: keyframe times must increase strictly");
    const double v = Eigen::Vector3d(b.pose.x - a.pose.x, b.pose.y - a.pose.y, b.pose.z - a.pose.z).norm() / dt;
    const double yaw = (b.pose.yaw - a.pose.yaw) / dt, pitch = (b.pose.pitch - a.pose.pitch) / dt,
                 roll = (b.pose.roll - a.pose.roll) / dt;
    const auto [smin, smax] = sin_range(std::min(a.pose.pitch, b.pose.pitch), std::max(a.pose.pitch, b.pose.pitch));
    const double cross = yaw * roll;
    const double worst = cross > 0 ? -2 * cross * smin : -2 * cross * smax;
    const double w = std::sqrt(std::max(0.0, yaw * yaw + pitch * pitch + roll * roll + worst));
    s.translational = std::max(s.translational, v);
    s.rotational = std::max(s.rotational, w);
  }
  return s;
}

MaxSpeed sampled_max_speed(const ObstacleMotion& motion, double t0, double t1, int samples) {
  if (!(t1 > t0) || samples < 1) throw InputError("sampled_max_speed: needs t1 > t0 and at least one interval");
  MaxSpeed s;
  const double dt = (t1 - t0) / samples;
  Pose prev = motion.pose(t0);
  for (int i = 1; i <= samples; ++i) {
    const Pose next = motion.pose(t0 + (t1 - t0) * i / samples);
    s.translational = std::max(s.translational, (next.translation() - prev.translation()).norm() / dt);
    // Angle of the relative rotation (AngleAxis of Rᵀ_prev·R_next lies in [0, π]).
    const double angle = Eigen::AngleAxisd(prev.linear().transpose() * next.linear()).angle();
    s.rotational = std::max(s.rotational, angle / dt);
    prev = next;
  }
  return s;
}

}  // namespace tvplan
