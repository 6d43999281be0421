// The image methods compared on their hardest case: a diffuser lit by an LED only through a specular path (the
// LED faces into a paraboloid mirror cup, whose collimated beam lights the underside of a white
// Lambertian plate). For the same image, the relative RMSE against a long reference versus
// time for bidirectional, forward-only (photons binned into pixels, 2° cone) and backward-only
// (plain path tracing that must find the 1 mm² die through the mirror). Prints the time each
// method needs to reach 5% and 2% RMSE and the ratios to bidirectional.
// The bidirectional method runs twice: with spheres of the pixel footprint (fixed blur) and
// with progressive radius reduction (α = 2/3), whose blur vanishes as passes add up.
// The reference is a bidirectional run with integration spheres starting at half the radius and
// shrinking (α = 1/2), many times their time, so that the runs' own blur counts as error; its own noise, known per
// pixel from its passes, is subtracted from the squared error (RMSE² = mean (y − ref)² − mean σ_ref²), and printed so
// one can judge it. The reference is kept in the temporary folder and reused by a later run with the same reference
// time.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "lampyris/trace/images/image_render.h"

using namespace lampyris;

namespace {

const char* kScene = R"(version: 1
geometry:
  - {name: cup, shape: {type: paraboloid, vertex: [0, 0, -5], axis: [0, 0, 1], focal_mm: 5, aperture_radius: 20}, material: aluminium}
  - {name: diffuser, shape: {type: rectangle, center: [0, 0, 25], normal: [0, 0, -1], up: [0, 1, 0], size: [50, 50]}, material: white}
materials:
  aluminium: {type: mirror, reflectance: 0.9}
  white: {type: lambert, reflectance: 0.8}
sources:
  - {name: led, position: [0, 0, 0], axis: [0, 0, -1], up: [0, 1, 0], emitter_mm: [1, 1], flux_lm: 20,
     distribution: lambertian, spectrum: {peak_nm: 600, fwhm_nm: 20}}
detectors:
  intensity: {axis: [1, 0, 0], up: [0, 0, 1], h_deg: [-10, 10, 1], v_deg: [-10, 10, 1]}
  images:
    - {name: underside, view: {h_deg: 0, v_deg: -40}, center: [0, 0, 20], pixels: [48, 48], pixel_mm: 1.25}
)";

struct Curve {
  std::vector<double> seconds, rmse;
};

double cpuSeconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

struct Reference {
  std::vector<double> Y, sigma;
};

// RMS over the reference's lit pixels (≥ 5% of its peak) of y − ref, less the reference's own
// noise in quadrature, relative to the reference's mean there. `raw` keeps the noise in.
double relativeRmse(const std::vector<double>& y, const Reference& ref, bool raw = false) {
  double lit = 0, peak = 0;
  for (double r : ref.Y) peak = std::max(peak, r);
  double sum2 = 0, sumRef = 0;
  for (size_t i = 0; i < ref.Y.size(); ++i) {
    if (ref.Y[i] < 0.05 * peak) continue;
    sum2 += (y[i] - ref.Y[i]) * (y[i] - ref.Y[i]) - (raw ? 0.0 : ref.sigma[i] * ref.sigma[i]);
    sumRef += ref.Y[i];
    ++lit;
  }
  return lit > 0 ? std::sqrt(std::max(0.0, sum2) / lit) / (sumRef / lit) : double(INFINITY);
}

bool readReference(const std::filesystem::path& file, size_t pixels, Reference& ref) {
  std::ifstream in(file, std::ios::binary);
  ref.Y.assign(pixels, 0);
  ref.sigma.assign(pixels, 0);
  in.read(reinterpret_cast<char*>(ref.Y.data()), std::streamsize(pixels * sizeof(double)));
  in.read(reinterpret_cast<char*>(ref.sigma.data()), std::streamsize(pixels * sizeof(double)));
  return bool(in);
}

double timeToReach(const Curve& c, double level) {
  // The first time after which the RMSE stays below `level` (noisy curves cross back).
  for (size_t i = 0; i < c.rmse.size(); ++i) {
    bool stays = true;
    for (size_t j = i; j < c.rmse.size(); ++j) stays = stays && c.rmse[j] <= level;
    if (stays) return c.seconds[i];
  }
  return INFINITY;
}

}  // namespace

int main(int argc, char** argv) {
  const double perMethod = argc > 1 ? std::atof(argv[1]) : 60;
  const double referenceSeconds = argc > 2 ? std::atof(argv[2]) : 4 * perMethod;
  const auto dir = std::filesystem::temp_directory_path() / "lampyris_bench_images";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "scene.yaml") << kScene;
  auto scene = loadScene((dir / "scene.yaml").string());
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.error().toString().c_str());
    return 2;
  }
  auto embree = EmbreeScene::build(*scene);
  if (!embree) {
    std::fprintf(stderr, "%s\n", embree.error().toString().c_str());
    return 2;
  }
  const ImageDetector& image = scene->images[0];
  const IntensityDetector* frame = &*scene->intensity;

  // Per method, the pass sizes that give it its best noise per second on this scene (a pass
  // costs a fixed overhead, and the bidirectional camera-side noise falls with the samples per
  // pixel while the photon side's cost grows with them).
  auto options = [&](ImageMethod m, double seconds, uint64_t seed, double alpha = 1) {
    ImageOptions o;
    o.radiusAlpha = alpha;
    o.method = m;
    o.seed = seed;
    o.limits.minPasses = 2;
    o.limits.targetNoise = 1e-9;
    o.limits.maxSeconds = seconds;
    o.photonsPerPass = m == ImageMethod::ForwardOnly ? 200000 : 50000;
    o.samplesPerPixel = m == ImageMethod::BackwardOnly ? 64 : 16;
    return o;
  };
  const size_t pixels = size_t(image.width) * size_t(image.height);
  Reference ref;
  const auto refFile = dir / ("reference_shrinking_" + std::to_string(long(referenceSeconds)) + "s.bin");
  if (readReference(refFile, pixels, ref)) {
    std::printf("reference: %s (delete it to trace a new one)\n", refFile.c_str());
  } else {
    std::printf("reference: bidirectional, half the integration radius shrinking with alpha 0.5, %.0f s\n",
                referenceSeconds);
    ImageOptions o = options(ImageMethod::Bidirectional, referenceSeconds, 1000, 0.5);
    o.radiusScale = 0.5;
    o.samplesPerPixel = 32;
    auto r = renderImage(*scene, **embree, image, frame, o);
    if (!r) {
      std::fprintf(stderr, "%s\n", r.error().toString().c_str());
      return 2;
    }
    std::printf("  %ld passes, noise %.2f%%, mean %.1f cd/m², max %.1f cd/m², mean radius %.3f footprints\n", r->passes,
                r->noise * 100, r->stats.meanCdM2, r->stats.maxCdM2, r->radiusScaleMean);
    ref.Y = r->Y;
    ref.sigma.resize(pixels);
    for (size_t i = 0; i < pixels; ++i) ref.sigma[i] = r->relNoise[i] * r->Y[i];
    std::ofstream out(refFile, std::ios::binary);
    out.write(reinterpret_cast<const char*>(ref.Y.data()), std::streamsize(pixels * sizeof(double)));
    out.write(reinterpret_cast<const char*>(ref.sigma.data()), std::streamsize(pixels * sizeof(double)));
  }
  {
    std::vector<double> zero(pixels, 0.0);
    const double refNoise =
        std::sqrt(std::max(0.0, std::pow(relativeRmse(zero, ref, true), 2) - std::pow(relativeRmse(zero, ref), 2)));
    std::printf("  reference noise (RMS σ over the lit pixels / their mean): %.2f%%\n", refNoise * 100);
  }

  struct Run {
    ImageMethod method;
    double alpha;
    Curve curve;
  };
  std::vector<Run> runs{{ImageMethod::Bidirectional, 2.0 / 3, {}},
                        {ImageMethod::Bidirectional, 1, {}},
                        {ImageMethod::ForwardOnly, 1, {}},
                        {ImageMethod::BackwardOnly, 1, {}}};
  for (auto& run : runs) {
    ImageOptions o = options(run.method, perMethod, 1, run.alpha);
    // CPU seconds of all threads: the machine is shared, and wall time would measure the load.
    const double cpu0 = cpuSeconds();
    o.afterPass = [&](long, double, const std::vector<double>& y) {
      run.curve.seconds.push_back(cpuSeconds() - cpu0);
      run.curve.rmse.push_back(relativeRmse(y, ref));
    };
    auto r = renderImage(*scene, **embree, image, frame, o);
    if (!r) {
      std::fprintf(stderr, "%s\n", r.error().toString().c_str());
      return 2;
    }
    std::printf(
        "\n%s (radius alpha %.2f): %ld passes in %.1f s wall (%ld photons, %d samples per pixel a pass; plan: "
        "%s)\n  cpu_s    rel_rmse\n",
        toString(run.method).c_str(), run.alpha, r->passes, r->seconds, r->photonsPerPass, r->plan.samplesPerPixel,
        r->plan.notes.front().c_str());
    for (size_t i = 0; i < run.curve.seconds.size(); i += std::max<size_t>(1, run.curve.seconds.size() / 12))
      std::printf("  %7.2f  %.4f\n", run.curve.seconds[i], run.curve.rmse[i]);
    std::printf("  %7.2f  %.4f (last; %.4f with the reference's noise left in)\n", run.curve.seconds.back(),
                run.curve.rmse.back(), relativeRmse(r->Y, ref, true));
  }
  std::printf(
      "\nCPU seconds (all threads) to reach a relative RMSE:\n| method | t(5%% RMSE) s | t(2%% RMSE) s | ratio 5%% | "
      "ratio 2%% |\n|---|---|---|---|---|\n");
  double b5 = 0, b2 = 0;  // bidirectional's times (extrapolated when beyond the run)
  for (const auto& run : runs) {
    const double t5 = timeToReach(run.curve, 0.05), t2 = timeToReach(run.curve, 0.02);
    // Beyond the run: extrapolate with RMSE² ∝ 1/t, the constant from the second half of the
    // curve (marked ~; valid once the error is noise, not bias).
    auto extrapolate = [&](double t, double level, char* buf) {
      if (std::isfinite(t)) {
        std::snprintf(buf, 32, "%.2f", t);
        return t;
      }
      double sum = 0;
      const size_t from = run.curve.rmse.size() / 2;
      for (size_t i = from; i < run.curve.rmse.size(); ++i)
        sum += run.curve.rmse[i] * run.curve.rmse[i] * run.curve.seconds[i];
      const double est = sum / double(run.curve.rmse.size() - from) / (level * level);
      std::snprintf(buf, 32, "~%.0f", est);
      return est;
    };
    char a[32], b[32];
    const double e5 = extrapolate(t5, 0.05, a), e2 = extrapolate(t2, 0.02, b);
    if (&run == &runs.front()) {  // the ratios are to bidirectional with radius reduction
      b5 = e5;
      b2 = e2;
    }
    std::printf("| %s, alpha %.2f | %s | %s | %.1f | %.1f |\n", toString(run.method).c_str(), run.alpha, a, b, e5 / b5,
                e2 / b2);
  }
  return 0;
}
