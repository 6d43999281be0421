#pragma once
// Inline SVG plots of the report (internal): the isocandela plot in (H, V) with the test points
// coloured by verdict, the CIE 1931 (x, y) diagram with the colour boundary, and the tolerance
// study's histograms.
#include <string>
#include <vector>

#include "lampyris/photometry/intensity_grid.h"
#include "lampyris/regulation/checker.h"

namespace lampyris::regulation::detail {

std::string verdictColour(Verdict v);  // fill colour of a verdict
// peakCd > 0: the top of the log colour scale (so several plots share one scale); 0: the grid's own peak.
std::string isocandelaSvg(const IntensityGrid& grid, const Verdicts& verdicts, double peakCd = 0);
std::string cieSvg(const Verdicts& verdicts);
// A histogram of `valuesCd` (cd) with vertical lines at the limits (0 / ∞: none), `title` on top.
std::string histogramSvg(const std::vector<double>& valuesCd, double minCd, double maxCd, const std::string& title);

}  // namespace lampyris::regulation::detail
