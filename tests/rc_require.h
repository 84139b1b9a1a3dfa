// tvplan tests — REQUIRE(condition, message): a rapidcheck property fails with the condition's
// text and a message streamed at full double precision, so a shrunk counterexample can be read.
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
