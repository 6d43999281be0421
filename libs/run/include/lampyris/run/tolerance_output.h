#pragma once
// What `lampyris tolerance` writes: tolerance.json (docs/scene-file.md, "Output files"),
// tolerance_samples.csv (one row per sample: its drawn values, verdict and per test point
// intensity) and the tolerance section of report.html.
#include <string>

#include "lampyris/regulation/report.h"
#include "lampyris/run/tolerance_study.h"

namespace lampyris::app {

// How the study's far fields were had: the nominal run, and the re-traced samples if any.
struct ToleranceRunInfo {
  ProgressiveSummary nominal;
  long retracedSamples = 0, passesPerSample = 0, photonsPerPass = 0;
  double retraceSeconds = 0;
  double seconds = 0, cpuSeconds = 0;  // the whole command: wall clock, and CPU of every thread
};

std::string toleranceJson(const ToleranceSummary& s, const std::string& scenePath, const ToleranceRunInfo& run);
std::string toleranceSamplesCsv(const ToleranceSummary& s);
// The section: the yield, the table of points, histograms of the points that do not always pass
// (the least passing first, at most 4) or, when all always pass, of the one closest to its limit.
regulation::ReportContext::ToleranceStudy toleranceReport(const ToleranceSummary& s, const ToleranceRunInfo& run);

}  // namespace lampyris::app
