// tvplan tests — helpers of the rapidcheck properties: REQUIRE(condition, message) fails the
// property with the condition's text and a message streamed at full double precision, so a shrunk
// counterexample can be read; uniform(lo, hi) draws a number in [lo, hi] that rapidcheck shrinks.
#pragma once

#include <rapidcheck.h>

#include <sstream>

#define REQUIRE(condition, message)            \
  do {                                        \
    if (!(condition)) {                       \
      std::ostringstream rc_ss_;              \
      rc_ss_.precision(17);                   \
      rc_ss_ << #condition << ": " << message; \
      RC_FAIL(rc_ss_.str());                  \
    }                                         \
  } while (0)

namespace tvplan {

/// A value in [lo, hi] on a grid of 2^24 steps (rapidcheck generates and shrinks integers).
inline double uniform(double lo, double hi) {
  constexpr int kSteps = 1 << 24;
  return lo + (hi - lo) * *rc::gen::inRange(0, kSteps + 1) / kSteps;
}

}  // namespace tvplan
