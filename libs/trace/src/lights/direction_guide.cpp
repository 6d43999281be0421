#include "lampyris/trace/lights/direction_guide.h"

#include <algorithm>
#include <functional>
#include <numeric>

namespace lampyris {

DirectionGuide::DirectionGuide(std::span<const double> usefulness, double floor) {
  const double total = std::accumulate(usefulness.begin(), usefulness.end(), 0.0);
  if (!(total > 0) || usefulness.size() != size_t(kCells)) return;
  std::vector<double> w(usefulness.size());
  for (size_t i = 0; i < w.size(); ++i) w[i] = floor / kCells + (1 - floor) * std::max(0.0, usefulness[i]) / total;
  density_ = Distribution2D(w, kCellsPerAxis, kCellsPerAxis);
  active_ = true;
  std::sort(w.begin(), w.end(), std::greater<>());
  double mass = 0;
  size_t cells = 0;
  while (cells < w.size() && mass < 0.9) mass += w[cells++];
  area90_ = double(cells) / kCells;
}

double DirectionGuide::warp(double a, double b, double& u1, double& u2) const {
  if (!active_) {
    u1 = a;
    u2 = b;
    return 1;
  }
  double pdf = 0;
  const Vec2d p = density_.sample(a, b, &pdf);
  u1 = std::clamp(p.x, 0.0, 1.0 - 1e-12);
  u2 = std::clamp(p.y, 0.0, 1.0 - 1e-12);
  return pdf > 0 ? 1 / pdf : 0;
}

int DirectionGuide::cellOf(double u1, double u2) {
  const int x = std::clamp(int(u1 * kCellsPerAxis), 0, kCellsPerAxis - 1);
  const int y = std::clamp(int(u2 * kCellsPerAxis), 0, kCellsPerAxis - 1);
  return y * kCellsPerAxis + x;
}

}  // namespace lampyris
