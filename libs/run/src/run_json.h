#pragma once
// run.json: what a run did (versions, scene, plan, settings, passes, energy, each image,
// receiver and the far field with its noise method), written by runJson from the run's outcome.
#include <string>

#include "lampyris/run/run_pipeline.h"

namespace lampyris::app {

std::string runJson(const RunOutcome& outcome, const RunOptions& options, int threads);

}  // namespace lampyris::app
