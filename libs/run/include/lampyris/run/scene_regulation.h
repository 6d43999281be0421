#pragma once
// What `evaluate` adds to a run: the scene's regulation, the check that its grid has a bin on
// every test point, and the report's context. The Python API's check() and save() use the same.
#include <string>

#include "lampyris/regulation/regulation.h"
#include "lampyris/regulation/report.h"
#include "lampyris/run/run_pipeline.h"

namespace lampyris::app {

// The regulation named by the scene's `regulation:` block (an error when it has none).
Result<regulation::Regulation> regulationOf(const Scene& scene);
// The regulation of such a block, read from the scene at `scenePath` (for its messages).
Result<regulation::Regulation> loadRegulationOf(const RegulationRequest& block, const std::string& scenePath);

// The grid must have a bin centred on every test point: the checker reads bins, it does not
// interpolate a coarse grid.
Status gridCoversRegulation(const Scene& scene, const regulation::Regulation& reg);

// report.json's context and report.html's page furniture for a finished run of `scenePath`.
regulation::ReportContext reportContextOf(const RunOutcome& outcome, const std::string& scenePath);

}  // namespace lampyris::app
