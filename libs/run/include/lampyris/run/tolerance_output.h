#pragma once
// What `lampyris tolerance` writes: tolerance.json (docs/scene-file.md, "Output files"),
// tolerance_samples.csv (one row per sample: its drawn values, verdict and per test point
// intensity) and the tolerance section of report.html.
#include <string>

#include "lampyris/regulation/report.h"
#include "lampyris/run/tolerance_study.h"

namespace lampyris::app {

// How the study's far fields were had: the nominal run, and the re-traced samples if any.
// One function's study in a `functions:` scene.
struct FunctionTolerance {
  std::string name;
  ToleranceSummary summary;
};

struct ToleranceRunInfo {
  ProgressiveSummary nominal;
  long retracedSamples = 0, passesPerSample = 0, photonsPerPass = 0;
  double retraceSeconds = 0;
  double seconds = 0, cpuSeconds = 0;  // the whole command: wall clock, and CPU of every thread
};

// With `functions`, `s` is the whole lamp's (lampTolerance) and each function's yield, points and
// sensitivities follow under "functions".
std::string toleranceJson(const ToleranceSummary& s, const std::string& scenePath, const ToleranceRunInfo& run,
                          const std::vector<FunctionTolerance>* functions = nullptr);
// With `functions`: the lamp's verdict, then each function's verdict and points, prefixed by its name.
std::string toleranceSamplesCsv(const ToleranceSummary& s, const std::vector<FunctionTolerance>* functions = nullptr);
// The section: the yield, the table of points, histograms of the points that do not always pass
// (the least passing first, at most 4) or, when all always pass, of the one closest to its limit.
regulation::ReportContext::ToleranceStudy toleranceReport(const ToleranceSummary& s, const ToleranceRunInfo& run);

}  // namespace lampyris::app
