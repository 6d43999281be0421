#pragma once
// Loads an inline scene and renders one of its images with fixed passes (tests only).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "lampyris/core/statistics.h"
#include "lampyris/trace/images/image_render.h"
#include "trace_harness.h"

namespace lampyris::testing {

inline ImageOptions fixedPasses(ImageMethod method, long passes, long photons, int spp, uint64_t seed = 1) {
  ImageOptions o;
  o.method = method;
  o.limits.minPasses = o.limits.maxPasses = passes;
  o.photonsPerPass = photons;
  o.samplesPerPixel = spp;
  o.limits.targetNoise = 1e-9;
  o.limits.maxSeconds = 1e9;
  o.seed = seed;
  return o;
}

inline ImageResult render(const LoadedScene& s, const ImageDetector& img, const ImageOptions& o) {
  const IntensityDetector* frame = s.scene.intensity ? &*s.scene.intensity : nullptr;
  auto r = renderImage(s.scene, *s.embree, img, frame, o);
  if (!r) {
    ADD_FAILURE() << r.error().toString();
    return {};
  }
  return std::move(*r);
}

// The F distribution's quantile: the f with P(F ≤ f) = p for F(d1, d2), by bisection in log f on
// P(F ≤ f) = I_{d1 f / (d1 f + d2)}(d1/2, d2/2).
inline double fQuantile(double p, double d1, double d2) {
  double lo = -30, hi = 30;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi), f = std::exp(mid);
    (incompleteBeta(d1 / 2, d2 / 2, d1 * f / (d1 * f + d2)) < p ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

// Whether an image's noise estimate is honest, from K seeds: the observed spread of the pixels
// between the runs over the standard error each run predicts from its own P passes, pooled over
// the pixels (sum of variances), and the band that ratio falls in when the prediction is honest.
// The pooled observed variance is tr(S), S the K seeds' sample covariance of the pixels
// (m = K − 1 dof): a weighted sum of χ²_m over the eigenvalues λ of the pixels' covariance Σ,
// close to tr(Σ)·χ²_ν/ν with ν = m·tr(Σ)²/tr(Σ²) (Satterthwaite: m·pixels for independent
// pixels of equal variance, m when one pixel or one common fluctuation dominates). tr(Σ) and
// tr(Σ²) are estimated without bias from the seeds' Gram matrix (Wishart moments). The pooled
// prediction averages K runs' variances of P − 1 dof each, of the same covariance shape:
// ν_pred = ν·K(P − 1)/m. So ratio² follows F(ν, ν_pred), and the band is its two-sided
// 1 − alpha interval, square-rooted. ν itself is estimated (their ratio is not unbiased, and is
// too high more often than not): the band's real false-alarm rate is above alpha, measured in
// test_image_noise.cpp (40 seeds: 6 % at 0.05, 2 % at 0.01, 1 % at 0.002).
struct NoiseHonesty {
  double ratio = INFINITY;
  double dofObserved = 0, dofPredicted = 0;
  double lower = 0, upper = INFINITY;
  double alpha = 0;  // the band's two-sided false-alarm rate
};

// Effective dof ν of tr(S) from K runs' pixel values (see NoiseHonesty), at most m·pixels.
inline double pooledVarianceDof(const std::vector<std::vector<double>>& runs) {
  const size_t k = runs.size(), n = runs.front().size();
  const double m = double(k) - 1;
  std::vector<double> mean(n, 0);
  for (const auto& r : runs)
    for (size_t i = 0; i < n; ++i) mean[i] += r[i] / double(k);
  std::vector<double> gram(k * k, 0);
  for (size_t a = 0; a < k; ++a)
    for (size_t b = 0; b <= a; ++b) {
      double g = 0;
      for (size_t i = 0; i < n; ++i) g += (runs[a][i] - mean[i]) * (runs[b][i] - mean[i]);
      gram[a * k + b] = gram[b * k + a] = g;
    }
  double trS = 0, trS2 = 0;
  for (size_t a = 0; a < k; ++a) trS += gram[a * k + a] / m;
  for (double g : gram) trS2 += g * g / (m * m);
  // E tr(S²) = (1 + 1/m) tr(Σ²) + tr(Σ)²/m and E tr(S)² = tr(Σ)² + 2 tr(Σ²)/m, solved.
  const double trSigma2 = m * (m * trS2 - trS * trS) / ((m + 2) * (m - 1));
  const double trSigmaSq = trS * trS - 2 * trSigma2 / m;
  const double most = m * double(n);
  return trSigma2 > 0 && trSigmaSq > 0 ? std::min(most, m * trSigmaSq / trSigma2) : most;
}

// NoiseHonesty of K runs' pixel values and their mean predicted variance per pixel (each run's
// predicted standard error squared, averaged over the runs), P passes a run.
inline NoiseHonesty noiseHonesty(const std::vector<std::vector<double>>& runs, const std::vector<double>& predictedVar,
                                 long passes, double alpha) {
  const double seeds = double(runs.size());
  NoiseHonesty h;
  h.alpha = alpha;
  double observed = 0, predicted = 0;
  for (size_t i = 0; i < predictedVar.size(); ++i) {
    double mean = 0, sum2 = 0;
    for (const auto& r : runs) mean += r[i] / seeds;
    for (const auto& r : runs) sum2 += (r[i] - mean) * (r[i] - mean);
    observed += sum2 / (seeds - 1);
    predicted += predictedVar[i];
  }
  if (!(predicted > 0)) return h;
  h.ratio = std::sqrt(observed / predicted);
  h.dofObserved = pooledVarianceDof(runs);
  h.dofPredicted = h.dofObserved * seeds * double(passes - 1) / (seeds - 1);
  h.lower = std::sqrt(fQuantile(alpha / 2, h.dofObserved, h.dofPredicted));
  h.upper = std::sqrt(fQuantile(1 - alpha / 2, h.dofObserved, h.dofPredicted));
  return h;
}

// Renders the image once per seed (options(k) for k = 0 … seeds − 1, each of `passes` passes)
// and measures NoiseHonesty at two-sided false-alarm `alpha`.
inline NoiseHonesty spreadOverPredictedNoise(const LoadedScene& s, const ImageDetector& img, int seeds, long passes,
                                             const std::function<ImageOptions(int)>& options, double alpha = 1e-3) {
  std::vector<std::vector<double>> runs;
  std::vector<double> predictedVar;
  for (int k = 0; k < seeds; ++k) {
    const auto r = render(s, img, options(k));
    if (r.passes != passes) ADD_FAILURE() << "run " << k << " took " << r.passes << " passes, expected " << passes;
    runs.push_back(r.Y);
    predictedVar.resize(r.Y.size(), 0);
    for (size_t i = 0; i < r.Y.size(); ++i) predictedVar[i] += std::pow(r.relNoise[i] * r.Y[i], 2) / seeds;
  }
  return noiseHonesty(runs, predictedVar, passes, alpha);
}

// Prints the measure and checks the ratio within its band.
inline void expectHonestNoise(const NoiseHonesty& h) {
  std::printf(
      "observed spread / predicted standard error = %.3f; effective dof %.0f observed, %.0f predicted; "
      "band at false alarm 1e-3 [%.3f, %.3f]\n",
      h.ratio, h.dofObserved, h.dofPredicted, h.lower, h.upper);
  EXPECT_GT(h.ratio, h.lower);
  EXPECT_LT(h.ratio, h.upper);
}

}  // namespace lampyris::testing
