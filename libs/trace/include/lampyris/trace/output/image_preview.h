#pragma once
// How an image is shown on a screen: the exposure of its true-colour view, the linear cd/m²
// scale of its false-colour luminance view, and the integer enlargement. The PNG files and the
// report's captions take these figures from previewOf, so they always agree.
//
// Each view is the image, enlarged by `pixelScale` (nearest neighbour, so every image pixel
// stays a sharp square), above its scale bar on black: 0 cd/m² at the bar's left end, its top at
// the right end, white tick marks labelled in cd/m² and the unit under the labels.
#include <algorithm>
#include <string>

#include "lampyris/trace/images/image_render.h"
#include "lampyris/trace/output/raster.h"

namespace lampyris {

// A scale bar: linear from 0 cd/m² to topCdM2, labelled ticks at multiples of tickCdM2 (1, 2,
// 2.5 or 5 × 10^k, at most 5 steps); topCdM2 is a multiple of the step.
struct BarScale {
  double topCdM2 = 1, tickCdM2 = 1;
};

struct ImagePreview {
  // True colour: linear sRGB = XYZ / whiteCdM2, so a D65 surface of luminance whiteCdM2 shows
  // as display white and any unclipped pixel shows with relative luminance Y / whiteCdM2. Chosen
  // so the 99th percentile, over the lit pixels (lit as in imageStatistics), of the largest
  // linear sRGB component is 1: 99 % of the lit pixels show without clipping, whatever their
  // colour (a red LED's pixels reach r = 1 at about a sixth of white's luminance). For near-white
  // light, the 99th percentile of the lit luminance. 1 cd/m² when nothing is lit.
  double whiteCdM2 = 1;
  BarScale trueColourBar;  // greys of D65 luminance 0 … top (white, clipped, above whiteCdM2)
  // False colour: viridis, linear from 0 to the bar's top (the 99th percentile of the lit
  // pixels' luminance rounded up to a tick); brighter pixels take the top colour.
  BarScale luminanceBar;
  // Screen pixels per image pixel along each axis: the smallest integer that makes the shorter
  // side ≥ kMinShortSidePx, but no more than keeps the longer side ≤ kMaxLongSidePx; ≥ 1.
  int pixelScale = 1;
  std::string unit = "cd/m2";  // under the bars (an illuminance map's: lx)
  static constexpr int kMinShortSidePx = 360, kMaxLongSidePx = 4096;
};

ImagePreview previewOf(const ImageResult& image);

// Where luminance L (cd/m²) sits on the false-colour scale, in [0, 1].
inline double scalePosition(const ImagePreview& p, double cdM2) {
  const double top = p.luminanceBar.topCdM2;
  return top > 0 && cdM2 > 0 ? std::min(1.0, cdM2 / top) : 0.0;
}

Raster trueColourView(const ImageResult& image, const ImagePreview& preview);
Raster luminanceView(const ImageResult& image, const ImagePreview& preview);

// Where a view puts image pixel (0, 0) and the scale bar: for tests and the report.
struct ViewLayout {
  int imageWidthPx = 0, imageHeightPx = 0;  // the enlarged image, at the top-left corner
  int barX = 0, barY = 0, barWidthPx = 0, barHeightPx = 0;
  int width = 0, height = 0;  // the whole view
};
ViewLayout viewLayout(const ImageResult& image, const ImagePreview& preview);

}  // namespace lampyris
