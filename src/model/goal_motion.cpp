// tvplan — goals that move as formulas of time (issue 17, item 2).
#include <muParser.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "model/build.h"

namespace tvplan {

namespace {

class GoalFormulaMotion final : public GoalMotion {
 public:
  GoalFormulaMotion(const std::vector<std::string>& formulas, std::vector<double> units, const std::string& file,
                    int line)
      : units_(std::move(units)) {
    for (size_t d = 0; d < formulas.size(); ++d) {
      auto p = std::make_unique<mu::Parser>();
      try {
        p->DefineVar("t", &t_);
        p->DefineConst("pi", 3.14159265358979323846);
        define_formula_functions(*p);
        p->SetExpr(formulas[d]);
        for (const auto& used : p->GetUsedVar())
          if (used.first != "t")
            throw InputError(file, line, "goal formula \"" + formulas[d] + "\" uses unknown name '" + used.first +
                                             "' (a formula may use t [s], pi and muparser's functions)");
        int n = 0;
        p->Eval(n);
        if (n != 1) throw InputError(file, line, "goal formula \"" + formulas[d] + "\" must be one expression, not a list");
      } catch (const mu::Parser::exception_type& e) {
        throw InputError(file, line, "goal formula \"" + formulas[d] + "\" does not parse: " + e.GetMsg());
      }
      parsers_.push_back(std::move(p));
    }
  }

  Eigen::VectorXd position(double t) const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return at(t);
  }
  Eigen::VectorXd velocity(double t) const override {
    constexpr double h = 1e-6;
    std::lock_guard<std::mutex> lock(mutex_);
    return (at(t + h) - at(t - h)) / (2 * h);
  }

 private:
  Eigen::VectorXd at(double t) const {
    t_ = t;
    Eigen::VectorXd q(static_cast<Eigen::Index>(parsers_.size()));
    for (size_t d = 0; d < parsers_.size(); ++d) q[static_cast<Eigen::Index>(d)] = parsers_[d]->Eval() * units_[d];
    return q;
  }

  std::vector<double> units_;
  std::vector<std::unique_ptr<mu::Parser>> parsers_;
  mutable double t_ = 0;        ///< the variable the parsers read
  mutable std::mutex mutex_;    ///< one evaluation at a time (the parsers share t_)
};

}  // namespace

std::shared_ptr<const GoalMotion> make_goal_formula_motion(const std::vector<std::string>& formulas,
                                                           const std::vector<double>& units, const std::string& file,
                                                           int line) {
  return std::make_shared<GoalFormulaMotion>(formulas, units, file, line);
}

}  // namespace tvplan
