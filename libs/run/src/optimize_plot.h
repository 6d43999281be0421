#pragma once
// report.html of `lampyris optimize`: the objective of every evaluation against its number, with
// its ±1σ bar, the best marked; the best design's parameters, objective and verdict; a link to its
// regulation report (best/report.html).
#include <string>

#include "lampyris/run/optimizer.h"

namespace lampyris::app {

std::string optimizeReportHtml(const OptimizeOutcome& outcome, const OptimizeSpec& spec, const std::string& scenePath);

}  // namespace lampyris::app
