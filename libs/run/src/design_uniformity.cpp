#include "design_uniformity.h"

#include <algorithm>
#include <cmath>

namespace lampyris::app {

namespace {

constexpr double kCellMm = 10, kLitShare = 0.1, kCellLitShare = 0.25;
constexpr int kPerspectiveCellPixels = 8;

double litThreshold(const std::vector<double>& Y) {
  std::vector<double> sorted(Y);
  std::sort(sorted.begin(), sorted.end());
  return kLitShare * sorted[size_t(0.99 * double(sorted.size() - 1))];
}

struct Cell {
  double mean = 0, sigma = 0;
};

}  // namespace

Result<Uniformity> imageUniformity(const ImageResult& image) {
  if (image.Y.empty()) return makeError("", 0, "image '" + image.name + "' has no pixels");
  const double lit = litThreshold(image.Y);
  if (!(lit > 0)) return makeError("", 0, "image '" + image.name + "' is dark: no uniformity to measure");
  const int cell = image.pixelMm > 0 ? std::max(1, int(std::lround(kCellMm / image.pixelMm))) : kPerspectiveCellPixels;
  std::vector<Cell> cells;
  for (int y0 = 0; y0 < image.height; y0 += cell)
    for (int x0 = 0; x0 < image.width; x0 += cell) {
      double sum = 0, variance = 0;
      int litPixels = 0, pixels = 0;
      for (int y = y0; y < std::min(y0 + cell, image.height); ++y)
        for (int x = x0; x < std::min(x0 + cell, image.width); ++x) {
          const size_t i = size_t(y) * size_t(image.width) + size_t(x);
          ++pixels;
          if (image.Y[i] < lit) continue;
          ++litPixels;
          sum += image.Y[i];
          const double s = image.Y[i] * image.relNoise[i];
          variance += s * s;
        }
      if (litPixels == 0 || litPixels < kCellLitShare * pixels) continue;
      cells.push_back({sum / litPixels, std::sqrt(variance) / litPixels});
    }
  if (cells.empty()) return makeError("", 0, "image '" + image.name + "' has no lit cell");
  const auto [lo, hi] =
      std::minmax_element(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) { return a.mean < b.mean; });
  Uniformity u;
  u.value = lo->mean / hi->mean;
  u.sigma = u.value * std::hypot(lo->sigma / lo->mean, hi->sigma / hi->mean);
  u.cells = int(cells.size());
  return u;
}

Result<Uniformity> receiverUniformity(const IlluminanceMap& map) {
  if (map.Y.empty() || !(map.maxLx > 0)) return makeError("", 0, "receiver '" + map.name + "' is dark");
  const auto [lo, hi] = std::minmax_element(map.Y.begin(), map.Y.end());
  const size_t a = size_t(lo - map.Y.begin()), b = size_t(hi - map.Y.begin());
  Uniformity u;
  u.value = *lo / *hi;
  u.sigma = u.value * std::hypot(map.relNoise[a], map.relNoise[b]);
  u.cells = int(map.Y.size());
  return u;
}

}  // namespace lampyris::app
