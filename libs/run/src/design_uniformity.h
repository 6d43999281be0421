#pragma once
// most_uniform's measure of an image (DESIGN.md §8): the lit area cut into cells 10 mm square
// (8 pixels for a perspective image), each cell's mean luminance over its lit pixels (those at
// 10 % or more of the image's 99th-percentile luminance; a cell counts with a quarter of its
// pixels lit), and U = min / max over the cells. Cells, not pixels: a pixel's noise would make
// min / max a measure of the noise. Its standard error from the pixels' (taken independent).
#include "lampyris/core/error.h"
#include "lampyris/trace/images/image_render.h"
#include "lampyris/trace/receivers/illuminance.h"

namespace lampyris::app {

struct Uniformity {
  double value = 0, sigma = 0;
  int cells = 0;
};

Result<Uniformity> imageUniformity(const ImageResult& image);
// A receiver's cells as they are (the receiver is placed over the lit area): min / max of their
// illuminance, its standard error from the two cells'.
Result<Uniformity> receiverUniformity(const IlluminanceMap& map);

}  // namespace lampyris::app
