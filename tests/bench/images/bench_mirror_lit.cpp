// A diffuser lit only through a mirror (tests/support/mirror_lit_diffuser.h), imaged from
// above at 64 × 64 pixels of 0.25 mm over the lit square's corner and edges, against its
// analytic luminance. Prints the per-pixel relative RMSE over the lit pixels against the image
// time (wall and CPU seconds) for the bidirectional method with fixed spheres and with radius
// reduction, and the time each needs to reach 9.4 % (the figure pbrt-v4's SPPM reaches on its
// version of this scene in about 283 s).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "lampyris/trace/images/image_render.h"
#include "mirror_lit_diffuser.h"

using namespace lampyris;
using Analytic = analytic::MirrorLitDiffuser;

namespace {

constexpr int kPixels = 64;
constexpr double kPixelMm = 0.25, kCenterX = 4, kCenterY = 4;  // x, y in [−4, 12] mm

std::vector<double> exactImage() {
  std::vector<double> y(size_t(kPixels * kPixels));
  for (int py = 0; py < kPixels; ++py)
    for (int px = 0; px < kPixels; ++px)
      y[size_t(py * kPixels + px)] = Analytic::pixelLuminance(kCenterX + (px - kPixels / 2.0) * kPixelMm,
                                                              kCenterY + (kPixels / 2.0 - py - 1) * kPixelMm, kPixelMm);
  return y;
}

// RMS of (y − exact) over the pixels the analytic answer lights, relative to their mean.
double relativeRmse(const std::vector<double>& y, const std::vector<double>& exact) {
  double sum2 = 0, sum = 0;
  long lit = 0;
  for (size_t i = 0; i < exact.size(); ++i) {
    if (!(exact[i] > 0)) continue;
    sum2 += (y[i] - exact[i]) * (y[i] - exact[i]);
    sum += exact[i];
    ++lit;
  }
  return std::sqrt(sum2 / double(lit)) / (sum / double(lit));
}

double cpuSeconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10;
  const auto dir = std::filesystem::temp_directory_path() / "lampyris_bench_mirror_lit";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "scene.yaml") << Analytic::scene("top", kCenterX, kCenterY, kPixels, kPixels, kPixelMm);
  auto scene = loadScene((dir / "scene.yaml").string());
  if (!scene) return std::fprintf(stderr, "%s\n", scene.error().toString().c_str()), 2;
  auto embree = EmbreeScene::build(*scene);
  if (!embree) return std::fprintf(stderr, "%s\n", embree.error().toString().c_str()), 2;
  const std::vector<double> exact = exactImage();
  std::printf("| radius | photons a pass | t(9.4%%) wall s | t(9.4%%) cpu s | passes | RMSE at end | mean radius |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const double alpha : {1.0, 2.0 / 3}) {
    ImageOptions o;
    o.method = ImageMethod::Bidirectional;
    o.limits.minPasses = 2;
    o.limits.targetNoise = 1e-9;
    o.limits.maxSeconds = seconds;
    o.photonsPerPass = 200000;
    o.radiusAlpha = alpha;
    double reachedWall = INFINITY, reachedCpu = INFINITY, last = INFINITY;
    const double cpu0 = cpuSeconds();
    o.afterPass = [&](long, double wall, const std::vector<double>& y) {
      last = relativeRmse(y, exact);
      if (last > 0.094) {
        reachedWall = reachedCpu = INFINITY;
      } else if (!std::isfinite(reachedWall)) {
        reachedWall = wall;
        reachedCpu = cpuSeconds() - cpu0;
      }
    };
    auto r = renderImage(*scene, **embree, scene->images[0], &*scene->intensity, o);
    if (!r) return std::fprintf(stderr, "%s\n", r.error().toString().c_str()), 2;
    std::printf("| %s | %ld | %.2f | %.2f | %ld | %.2f %% | %.3f |\n", alpha < 1 ? "alpha 2/3" : "fixed",
                r->photonsPerPass, reachedWall, reachedCpu, r->passes, last * 100, r->radiusScaleMean);
  }
  return 0;
}
