#include "lampyris/trace/output/image_preview.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "lampyris/trace/images/image_accumulator.h"

namespace lampyris {

namespace {

constexpr Rgb8 kWhite{255, 255, 255}, kBlack{0, 0, 0};
constexpr int kLabelScale = 2;  // font pixels of the labels: 6 × 10 screen pixels per character
constexpr int kMinBarWidthPx = 300, kMarginPx = 12, kGapPx = 8, kBarHeightPx = 16, kTickPx = 5;

// Entry q (a fraction) of the sorted values of `of(i)` over the lit pixels i; 0 if none.
template <class Of>
double litPercentile(const ImageResult& img, double q, Of of) {
  const ImageStats stats = imageStatistics(img.Y);
  std::vector<double> lit;
  for (size_t i = 0; i < img.Y.size(); ++i)
    if (std::isfinite(img.Y[i]) && img.Y[i] > 0 && img.Y[i] >= stats.litThresholdCdM2) {
      const double v = of(i);
      if (std::isfinite(v)) lit.push_back(v);
    }
  if (lit.empty()) return 0;
  std::sort(lit.begin(), lit.end());
  return lit[std::min(lit.size() - 1, size_t(q * double(lit.size())))];
}

// Ticks: the smallest of 1, 2, 2.5, 5 × 10^k that splits [0, top] into at most 5 steps; the
// bar ends at the first tick at or above `top`.
BarScale barScaleOver(double top) {
  constexpr int kMaxTicks = 5;
  const double decade = std::pow(10.0, std::floor(std::log10(top / kMaxTicks)));
  double step = 10 * decade;
  for (double m : {1.0, 2.0, 2.5, 5.0})
    if (top / (m * decade) <= kMaxTicks + 1e-9) {
      step = m * decade;
      break;
    }
  return {std::ceil(top / step * (1 - 1e-12)) * step, step};
}

// A tick label: %g with its exponent compact (1.5e6, 2e-5), so labels stay short.
std::string label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  std::string s = buf;
  const size_t e = s.find('e');
  if (e == std::string::npos) return s;
  std::string exponent = s.substr(e + 1);
  const bool negative = exponent[0] == '-';
  exponent.erase(0, exponent.find_first_not_of("+-0"));
  return s.substr(0, e + 1) + (negative ? "-" : "") + (exponent.empty() ? "0" : exponent);
}

// The bar under a view: `colourAt(t)` from its left end (t = 0, 0 cd/m²) to its right end
// (t = 1, topCdM2), ticks at multiples of the step, labels and the unit below.
template <class ColourAt>
void drawScaleBar(Raster& r, const ViewLayout& l, const BarScale& bar, const std::string& unit, ColourAt colourAt) {
  const double topCdM2 = bar.topCdM2;
  for (int x = 0; x < l.barWidthPx; ++x)
    r.fill(l.barX + x, l.barY, 1, l.barHeightPx, colourAt(double(x) / std::max(1, l.barWidthPx - 1)));
  const int labelY = l.barY + l.barHeightPx + kTickPx + 3;
  int lastLabelEnd = -1000;
  for (int k = 0; k * bar.tickCdM2 <= topCdM2 * (1 + 1e-9); ++k) {
    const double v = k * bar.tickCdM2;
    const int x = l.barX + int(std::lround(v / topCdM2 * (l.barWidthPx - 1)));
    r.fill(x, l.barY + l.barHeightPx, 1, kTickPx, kWhite);
    const std::string s = label(v);
    const int w = Raster::textWidth(s, kLabelScale), x0 = std::clamp(x - w / 2, 0, r.width() - w);
    if (x0 < lastLabelEnd + 6) continue;  // no overlapping labels: the tick stays, unlabelled
    r.text(x0, labelY, s, kLabelScale, kWhite);
    lastLabelEnd = x0 + w;
  }
  r.text(l.barX, labelY + 5 * kLabelScale + 5, unit, kLabelScale, kWhite);
}

template <class PixelColour>
Raster view(const ImageResult& img, const ImagePreview& p, PixelColour pixelColour) {
  const ViewLayout l = viewLayout(img, p);
  Raster r(l.width, l.height, kBlack);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      r.fill(x * p.pixelScale, y * p.pixelScale, p.pixelScale, p.pixelScale,
             pixelColour(size_t(y) * size_t(img.width) + size_t(x)));
  return r;
}

}  // namespace

ImagePreview previewOf(const ImageResult& img) {
  ImagePreview p;
  const double white = litPercentile(img, 0.99, [&](size_t i) {
    const LinearRgb l = linearSrgb({img.X[i], img.Y[i], img.Z[i]}, 1);
    return std::max({l.r, l.g, l.b});
  });
  p.whiteCdM2 = white > 0 && std::isfinite(white) ? white : 1;
  p.trueColourBar = barScaleOver(p.whiteCdM2);
  const double top = litPercentile(img, 0.99, [&](size_t i) { return img.Y[i]; });
  p.luminanceBar = barScaleOver(top > 0 && std::isfinite(top) ? top : 1);
  const int shortSide = std::max(1, std::min(img.width, img.height)),
            longSide = std::max(1, std::max(img.width, img.height));
  const int wanted = (ImagePreview::kMinShortSidePx + shortSide - 1) / shortSide;
  p.pixelScale = std::max(1, std::min(wanted, ImagePreview::kMaxLongSidePx / longSide));
  return p;
}

ViewLayout viewLayout(const ImageResult& img, const ImagePreview& p) {
  ViewLayout l;
  l.imageWidthPx = img.width * p.pixelScale;
  l.imageHeightPx = img.height * p.pixelScale;
  l.width = std::max(l.imageWidthPx, kMinBarWidthPx + 2 * kMarginPx);
  l.barX = kMarginPx;
  l.barY = l.imageHeightPx + kGapPx;
  l.barWidthPx = l.width - 2 * kMarginPx;
  l.barHeightPx = kBarHeightPx;
  l.height = l.barY + kBarHeightPx + kTickPx + 3 + 2 * (5 * kLabelScale + 5) + 2;
  return l;
}

Raster trueColourView(const ImageResult& img, const ImagePreview& p) {
  Raster r = view(img, p, [&](size_t i) { return displaySrgb8({img.X[i], img.Y[i], img.Z[i]}, p.whiteCdM2); });
  // D65 greys up to the white, white (clipped) above.
  const BarScale& bar = p.trueColourBar;
  drawScaleBar(r, viewLayout(img, p), bar, p.unit, [&](double t) {
    const auto b = static_cast<unsigned char>(std::lround(srgbEncode(t * bar.topCdM2 / p.whiteCdM2) * 255));
    return Rgb8{b, b, b};
  });
  return r;
}

Raster luminanceView(const ImageResult& img, const ImagePreview& p) {
  Raster r = view(img, p, [&](size_t i) { return falseColour(scalePosition(p, img.Y[i])); });
  drawScaleBar(r, viewLayout(img, p), p.luminanceBar, p.unit, [](double t) { return falseColour(t); });
  return r;
}

}  // namespace lampyris
