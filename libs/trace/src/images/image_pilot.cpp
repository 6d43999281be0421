// The image pilot: one camera pass whose samples are kept apart (each a whole-pixel estimate
// of its own) and, when the image has a photon pass, one pass of photons into their visibility
// points. From it: per light, which direction numbers brought light to what the camera sees
// (the photon guides), and per pixel the mean and spread of a sample (the adaptive allocation,
// pixel_samples.h). Its random streams are its own and it is not part of the image; every
// process and every resume computes the same pilot.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "images/image_pass.h"
#include "lampyris/core/sobol.h"
#include "lampyris/trace/images/photon_balance.h"
#include "lampyris/trace/images/photon_gather.h"

namespace lampyris::image_pass {

namespace {

constexpr size_t kPilotSlotBudget = size_t(1) << 24;  // samples the pilot keeps apart (24 B each)

// Samples per pixel in the pilot: the passes' own count (so the pilot costs at most a pass's
// camera paths), at most 64, fewer on very large images (the pilot holds every sample apart),
// at least 2 (a spread needs two).
int pilotSamplesPerPixel(int uniform, size_t pixels) {
  const long fit = long(kPilotSlotBudget / std::max<size_t>(1, pixels));
  return int(std::clamp<long>(std::min<long>({long(uniform), fit, 64L}), 2, 64));
}

// Per pixel, the mean and standard deviation of its n samples' Y (slot = pixel·n + s).
PilotPixels pilotPixels(const std::vector<XYZ>& slot, int n, int W, int H) {
  PilotPixels p;
  p.width = W;
  p.height = H;
  p.samples = n;
  const size_t pixels = size_t(W) * size_t(H);
  p.meanY.assign(pixels, 0);
  p.spreadY.assign(pixels, 0);
  for (size_t i = 0; i < pixels; ++i) {
    double sum = 0, sum2 = 0;
    for (int s = 0; s < n; ++s) {
      const double y = slot[i * size_t(n) + size_t(s)].Y;
      sum += y;
      sum2 += y * y;
    }
    p.meanY[i] = sum / n;
    p.spreadY[i] = std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1)));
  }
  return p;
}

}  // namespace

// The pilot's camera pass: n samples per pixel, each into its own slot (pixel·n + s), their
// points up to the cap; returns the rays it cast.
long PassRunner::tracePilotCamera(int n, std::vector<XYZ>& slot, std::vector<VisibilityPoint>& points) const {
  const int W = camera.width();
  const CameraTracer tracer(scene, embree, camera, nodes, lights, cameraSettings(0));
  auto traceRow = [&](int row, std::vector<VisibilityPoint>& rowPoints) {
    for (int x = 0; x < W; ++x) {
      const uint32_t pixel = uint32_t(row * W + x);
      for (int s = 0; s < n; ++s) {
        const uint32_t k = pixel * uint32_t(n) + uint32_t(s);
        Rng rng(seed, kPilotCameraStream, k);
        PathSampler sampler(uint32_t(s), mixBits(seed, uint64_t(kPilotPass), pixel), rng);
        tracer.tracePath(pixel, 1.0, sampler, rowPoints, slot[k], k);
      }
    }
  };
  // Past the visibility-point cap the pilot keeps only the samples' direct light.
  auto keep = [&](std::vector<VisibilityPoint>& rp) {
    if (long(points.size() + rp.size()) <= opt.maxVisibilityPoints) points.insert(points.end(), rp.begin(), rp.end());
  };
  return traceRowBlocks<std::vector<VisibilityPoint>>(camera.height(), traceRow, keep);
}

void PassRunner::runPilot() {
  const bool guide = opt.guidePhotons && plan.photonPass;
  const bool adapt = opt.adaptiveSampling && plan.method != ImageMethod::ForwardOnly && plan.samplesPerPixel > 1;
  const bool balancing = wantsBalance && plan.photonPass;
  if (!guide && !adapt && !balancing) return;
  const int n = pilotSamples = pilotSamplesPerPixel(plan.samplesPerPixel, pixels());
  std::vector<XYZ> slot(pixels() * size_t(n));
  std::vector<VisibilityPoint> points;
  const long cameraRays = tracePilotCamera(n, slot, points);
  // For the balance: each sample's camera part, and the odd half of the photons (probe).
  PhotonPassProbe probe{std::vector<float>(balancing ? slot.size() : 0, 0.0f), 0};
  PilotSlots kept{n, std::vector<float>(probe.oddY.size()), {}};
  for (size_t k = 0; k < kept.cameraY.size(); ++k) kept.cameraY[k] = float(slot[k].Y);
  PhotonPassProbe* measure = balancing ? &probe : nullptr;
  const bool photons = plan.photonPass && !points.empty();
  if (photons) {
    const VisibilityGrid surfaces(points, false);
    const VisibilityGrid volumes = plan.media ? VisibilityGrid(points, true) : VisibilityGrid();
    const PhotonGatherInput in{&points, &surfaces, &volumes, nullptr};
    if (guide) {
      pilotUsefulness = photonUsefulness(scene, embree, lights, nodes, in, seed, kPilotPass, opt.photonsPerPass, walk,
                                         &slot, measure);
      const size_t cells = size_t(DirectionGuide::kCells);
      for (size_t l = 0; l < lights.size(); ++l)
        guides.emplace_back(std::span<const double>(pilotUsefulness).subspan(l * cells, cells), kGuideFloor);
    } else {
      gatherPhotons(scene, embree, lights, nodes, in, seed, kPilotPass, opt.photonsPerPass, walk, slot, nullptr,
                    measure);
    }
  }
  if (adapt) {
    // A quarter of the uniform count everywhere: no pixel's noise grows more than twofold, and
    // a rare bright path in a dark pixel (a sliver of a die image the pilot missed) weighs no
    // more than four times what it would with uniform samples.
    const int floor = std::max(1, plan.samplesPerPixel / 4), cap = std::min(65535, 128 * plan.samplesPerPixel);
    samples = allocatePixelSamples(pilotPixels(slot, n, camera.width(), camera.height()),
                                   long(pixels()) * plan.samplesPerPixel, floor, cap);
  }
  if (!photons || !balancing) return;
  kept.oddPhotonY = std::move(probe.oddY);
  PhotonBalanceInput in;
  in.shares = measurePhotonNoiseShares(kept, slot, samples, plan.samplesPerPixel);
  in.pilotPhotons = opt.photonsPerPass;
  in.cameraRaysPerPass = double(cameraRays) * double(plan.samplesPerPixel) / double(n);
  in.pilotPhotonRays = double(probe.rays);
  balance = balancePhotons(in, photonFloor(opt.photonsPerPass), opt.photonsPerPass);
}

std::string guideNote(const std::string& who, const Light& light, const DirectionGuide& g, long pilotPhotons) {
  const std::string name = "source '" + light.name() + "'";
  char buf[320];
  if (g.active())
    std::snprintf(buf, sizeof buf,
                  "%s: photons of %s guided by a pilot of %ld photons: %.0f %% of them into the %.1f %% of "
                  "directions that reached what the camera sees, %.0f %% spread over all",
                  who.c_str(), name.c_str(), pilotPhotons, 100 * (1 - kGuideFloor), 100 * g.areaOfNinetyPercent(),
                  100 * kGuideFloor);
  else
    std::snprintf(buf, sizeof buf, "%s: photons of %s unguided (its pilot photons reached nothing seen)", who.c_str(),
                  name.c_str());
  return buf;
}

std::string allocationNote(const std::string& who, const PassRunner& r) {
  const SampleAllocation& a = r.samples;
  const auto [lo, hi] = std::minmax_element(a.perPixel.begin(), a.perPixel.end());
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%s: adaptive camera samples from a pilot of %d per pixel: %d to %d per pixel and pass "
                "(mean %.1f), most where the pilot's %ld lit pixels vary most",
                who.c_str(), r.pilotSamples, int(*lo), int(*hi), double(a.total) / double(a.perPixel.size()),
                a.litPixels);
  return buf;
}

}  // namespace lampyris::image_pass
