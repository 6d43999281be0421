#pragma once
// A stage's progress: the caller's callback and, on a terminal only (never in CI logs), one
// updating line on stderr (pass, photons, noise now, time left).
#include <functional>
#include <string>

#include "lampyris/run/run_pipeline.h"

namespace lampyris::app {

bool showProgress();
// After every round of a stage ("far field", "image 'hv'").
std::function<void(const DriverProgress&)> progressLine(const std::string& stage, const RunOptions& o);
// Ends the stage's line.
void endProgressLine();

}  // namespace lampyris::app
