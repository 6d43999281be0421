#include "lampyris/trace/images/pixel_samples.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "lampyris/trace/images/image_accumulator.h"

namespace lampyris {

namespace {

// Each lit pixel's relative spread s/μ; zero elsewhere.
std::vector<double> relativeSpread(const PilotPixels& p, std::vector<bool>& lit, long* litCount) {
  const ImageStats stats = imageStatistics(p.meanY);
  std::vector<double> a(p.meanY.size(), 0.0);
  lit.assign(a.size(), false);
  *litCount = 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (p.meanY[i] > 0 && p.meanY[i] >= stats.litThresholdCdM2) {
      a[i] = p.spreadY[i] / p.meanY[i];
      lit[i] = true;
      ++*litCount;
    }
  return a;
}

// A pixel the pilot found dark beside a lit one may be a sliver of the lit area that its few
// samples missed: it takes the relative spread such a pixel has, √(n + 1) for n samples (its
// lit share, after n misses, about 1/(n + 2)).
void markUnseenEdges(std::vector<double>& a, const std::vector<bool>& lit, int W, int H, int pilotSamples) {
  const double unseen = std::sqrt(double(pilotSamples) + 1);
  std::vector<double> out = a;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const size_t i = size_t(y) * size_t(W) + size_t(x);
      if (lit[i]) continue;
      bool besideLit = false;
      for (int dy = -1; dy <= 1 && !besideLit; ++dy)
        for (int dx = -1; dx <= 1 && !besideLit; ++dx) {
          const int xx = x + dx, yy = y + dy;
          besideLit = xx >= 0 && yy >= 0 && xx < W && yy < H && lit[size_t(yy) * size_t(W) + size_t(xx)];
        }
      if (besideLit) out[i] = std::max(out[i], unseen);
    }
  a.swap(out);
}

// The largest value over each pixel's 3 × 3 neighbourhood.
std::vector<double> neighbourhoodMax(const std::vector<double>& a, int W, int H) {
  std::vector<double> m(a.size(), 0.0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      double v = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx >= 0 && yy >= 0 && xx < W && yy < H) v = std::max(v, a[size_t(yy) * size_t(W) + size_t(xx)]);
        }
      m[size_t(y) * size_t(W) + size_t(x)] = v;
    }
  return m;
}

long countFor(const std::vector<double>& a, double k, int floor, int cap, std::vector<uint16_t>* out) {
  long total = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const int n = std::clamp(int(std::lround(k * a[i])), floor, cap);
    total += n;
    if (out) (*out)[i] = uint16_t(n);
  }
  return total;
}

}  // namespace

SampleAllocation allocatePixelSamples(const PilotPixels& pilot, long budget, int floor, int cap) {
  assert(floor >= 1 && cap >= floor && cap <= 65535);
  assert(pilot.meanY.size() == size_t(pilot.width) * size_t(pilot.height));
  SampleAllocation s;
  s.floor = floor;
  s.cap = cap;
  std::vector<bool> lit;
  std::vector<double> spread = relativeSpread(pilot, lit, &s.litPixels);
  markUnseenEdges(spread, lit, pilot.width, pilot.height, pilot.samples);
  const std::vector<double> a = neighbourhoodMax(spread, pilot.width, pilot.height);
  s.perPixel.assign(a.size(), uint16_t(floor));
  // Σ n(k) grows with k: bisect for the largest k within the budget (the floor alone may be over it).
  double lo = 0, hi = 1;
  while (countFor(a, hi, floor, cap, nullptr) < budget && hi < 1e12) hi *= 2;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (countFor(a, mid, floor, cap, nullptr) <= budget ? lo : hi) = mid;
  }
  s.total = countFor(a, lo, floor, cap, &s.perPixel);
  return s;
}

}  // namespace lampyris
