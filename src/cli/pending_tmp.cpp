#include "cli/commands.h"
namespace tvplan::cli {
int run_plan(const PlanOptions&) { throw InputError("plan: not built yet"); }
int run_rate(const RateOptions&) { throw InputError("rate: not built yet"); }
int run_verify(const VerifyOptions&) { throw InputError("verify: not built yet"); }
int run_render(const RenderCommandOptions&) { throw InputError("render: not built yet"); }
}
