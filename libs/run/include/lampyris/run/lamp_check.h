#pragma once
// What `evaluate` does with a `functions:` scene (shared DESIGN.md section 9): every function's
// regulation, the ratio rules between them, and the lamp's check from one trace's far fields
// (FunctionFarFields). The Python API's check() and save() use the same.
#include <functional>
#include <vector>

#include "lampyris/regulation/lamp.h"
#include "lampyris/run/function_far_fields.h"
#include "lampyris/scene/scene.h"

namespace lampyris::app {

struct LampRegulations {
  std::vector<regulation::LampFunction> functions;  // in the scene's order
  std::vector<regulation::RatioPairing> ratios;     // the rules that apply between them
};

// Each function's regulation (an error names the function's `regulation:` line), each covered
// by the scene's intensity grid, and the ratio rules that pair them.
Result<LampRegulations> lampRegulationsOf(const Scene& scene);

// Every function (and its failed "D" lamps) and every ratio at `options.confidence`.
Result<regulation::LampVerdicts> checkLamp(const LampRegulations& regs, const FunctionFarFields& far,
                                           const regulation::CheckOptions& options = {});

// The tracer's stop rule: every verdict of every function and ratio decided.
std::function<bool(const FunctionFarFields&)> makeLampStopRule(LampRegulations regs,
                                                               regulation::CheckOptions options = {});

}  // namespace lampyris::app
