// tvplan — the termination condition of the search. It lives in termination/termination.h,
// below the ratings and the verification, which ask it too; this header keeps the planner's
// include working.
#pragma once

#include "termination/termination.h"
