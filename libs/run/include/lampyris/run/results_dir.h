#pragma once
// An `evaluate` output folder read back (docs/scene-file.md, "Output files"): the regulation its
// report.json names, its intensity.csv in the convention its run.json states, and the noise the
// run wrote there (the chromaticity's standard error, the noise method), so the grid is judged
// as the run judged it.
#include <string>

#include "lampyris/core/error.h"
#include "lampyris/photometry/intensity_grid.h"
#include "lampyris/regulation/regulation.h"

namespace lampyris {

struct EvaluatedResults {
  regulation::Request request;  // standard, function, category, colour of report.json
  std::string reportVerdict;    // report.json "verdict"
  IntensityGrid grid;           // intensity.csv
};

// Errors "DIR/report.json:LINE: found X, expected Y": a folder without report.json, intensity.csv
// or run.json, a lamp report of several functions (no single regulation), unreadable JSON.
Result<EvaluatedResults> readEvaluatedResults(const std::string& dir);

}  // namespace lampyris
