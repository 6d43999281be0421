#include "lampyris/trace/images/photon_balance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lampyris/trace/images/image_accumulator.h"

namespace lampyris {

namespace {
constexpr double kLeastCameraShare = 0.01;  // of the samples' spread: the camera share's floor
constexpr long kFewestPhotons = 1000;
constexpr long kFloorDivisor = 100;

long twoSignificantDigits(double n) {
  if (!(n >= 1)) return 1;
  const double unit = std::pow(10.0, std::max(0.0, std::floor(std::log10(n)) - 1));
  return long(std::llround(n / unit) * unit);
}
}  // namespace

PhotonNoiseShares measurePhotonNoiseShares(const PilotSlots& slots, const std::vector<XYZ>& whole,
                                           const SampleAllocation& samples, int uniformSamples) {
  const size_t n = size_t(slots.samplesPerPixel), pixels = whole.size() / n;
  std::vector<double> mean(pixels, 0);
  for (size_t i = 0; i < pixels; ++i)
    for (size_t s = 0; s < n; ++s) mean[i] += whole[i * n + s].Y / double(n);
  const ImageStats stats = imageStatistics(mean);
  PhotonNoiseShares q;
  double camera = 0, spread = 0;
  for (size_t i = 0; i < pixels; ++i) {
    const double m = mean[i];
    if (!(m > 0) || m < stats.litThresholdCdM2) continue;
    ++q.litPixels;
    double sumD = 0, sumD2 = 0, sumY2 = 0;
    for (size_t s = 0; s < n; ++s) {
      const size_t k = i * n + s;
      const double d = whole[k].Y - double(slots.cameraY[k]) - 2 * double(slots.oddPhotonY[k]);
      sumD += d;
      sumD2 += d * d;
      sumY2 += whole[k].Y * whole[k].Y;
    }
    const double slotVar = sumD2 / double(n), pixelVar = sumD * sumD / double(n * n);
    const double shared = (pixelVar - slotVar / double(n)) / (1 - 1 / double(n)), alone = slotVar - shared;
    const double spread2 = (sumY2 - double(n) * m * m) / double(n - 1);
    const double k = double(std::max(1, samples.at(i, uniformSamples)));
    q.photons += (shared + alone / k) / (m * m);
    camera += (spread2 - alone) / k / (m * m);
    spread += spread2 / k / (m * m);
  }
  q.photons = std::max(0.0, q.photons);
  q.camera = std::max(camera, kLeastCameraShare * spread);
  return q;
}

PhotonBalance balancePhotons(const PhotonBalanceInput& in, long floor, long cap) {
  PhotonBalance b;
  b.shares = in.shares;
  b.pilotPhotons = in.pilotPhotons;
  const double n0 = double(in.pilotPhotons);
  const double raysPerPhoton = n0 > 0 ? in.pilotPhotonRays / n0 : 0;
  const PhotonNoiseShares& q = in.shares;
  double n = double(cap);
  if (q.litPixels > 0 && raysPerPhoton > 0 && in.cameraRaysPerPass > 0 && q.camera > 0)
    n = std::sqrt(q.photons * n0 * in.cameraRaysPerPass / (q.camera * raysPerPhoton));
  b.photonsPerPass = std::clamp(twoSignificantDigits(n), std::min(floor, cap), cap);
  const double photonNoise = n0 > 0 ? q.photons * n0 / double(b.photonsPerPass) : 0;
  b.photonShareOfNoise = q.camera + photonNoise > 0 ? photonNoise / (q.camera + photonNoise) : 0;
  const double photonRays = raysPerPhoton * double(b.photonsPerPass);
  b.photonShareOfRays = photonRays + in.cameraRaysPerPass > 0 ? photonRays / (photonRays + in.cameraRaysPerPass) : 0;
  return b;
}

long photonFloor(long photonsPerPass) {
  return std::min(photonsPerPass, std::max(kFewestPhotons, photonsPerPass / kFloorDivisor));
}

std::string balanceNote(const std::string& who, const PhotonBalance& b, long photonsPerPass) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%s: %ld photons per pass (the plan's choice from the pilot, at most photons_per_pass %ld): the "
                "photons carry %.2g %% of the noise over lit pixels and %.2g %% of the rays of a pass",
                who.c_str(), b.photonsPerPass, photonsPerPass, 100 * b.photonShareOfNoise, 100 * b.photonShareOfRays);
  return buf;
}

}  // namespace lampyris
