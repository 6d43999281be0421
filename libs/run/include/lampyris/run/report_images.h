#pragma once
// An image as report.html shows it: its two views (true colour, false-colour luminance) with
// captions that state the exposure and the cd/m² scale, and its figures (luminance, uniformity,
// noise, how it was made), every number with its unit.
#include <string>
#include <vector>

#include "lampyris/regulation/report.h"
#include "lampyris/trace/images/image_render.h"

namespace lampyris::app {

// `dir`: where writeImageFiles put the image's PNGs.
regulation::ReportContext::Image reportImageOf(const ImageResult& image, const std::string& dir);
// The images of a finished run in `dir` (check --results), from its run.json and PNGs, with the
// same captions and figures as evaluate's: each images[] entry that states its preview and whose
// two PNGs are there. None when run.json is missing or unreadable.
std::vector<regulation::ReportContext::Image> reportImagesOfResults(const std::string& dir);

}  // namespace lampyris::app
