#pragma once
// How many photons an image's pass traces beside its camera samples: chosen from the pilot so
// that the image reaches its noise target in the least time.
//
// The image's noise measure squared (the mean over lit pixels of the squared relative standard
// error) falls as 1/passes. One pass contributes Q(N) = Q_cam + Q_ph·N₀/N: the camera samples'
// share (where they land in the pixel, the direct light they see, which surfaces their
// visibility points lie on) and the photons' share, which the pilot measures at its N₀ photons.
// A pass costs R_cam + r_ph·N rays (camera rays, rays per photon). The time to a noise target
// is ∝ Q(N)·(R_cam + r_ph·N), least at
//     N* = √(Q_ph·N₀·R_cam / (Q_cam·r_ph)),
// where the photons' time and their share of the noise are in the same ratio as the camera's.
// The optimum is flat: half or twice N* costs 12.5 % more time. The choice depends only on
// the pilot (deterministic ray counts, no clock), so every process and every resume takes the
// same one. Any N gives an unbiased image; only its time to the target changes.
#include <cstdint>
#include <string>
#include <vector>

#include "lampyris/trace/pixel_samples.h"

namespace lampyris {

// What the pilot measured, per lit pixel summed (any common normalisation).
struct PhotonNoiseShares {
  double camera = 0;  // Q_cam: Σ relative variance of a pass's camera part over lit pixels
  double photons = 0;  // Q_ph: the same of its photon part, at the pilot's photons
  long litPixels = 0;
};

// The pilot's pixels (its samples' mean and spread, photon part included), the photon part of
// each pixel's pilot estimate (cd/m²) and that of the odd half of the pilot's photon chunks (an
// independent half: Var ≈ (photon − 2·odd)²), and the samples per pixel a pass will take.
// The spread of the samples also holds the photon noise where their points gather different
// photons: the camera share is the spread's less the photons', at least 1 % of the spread's.
PhotonNoiseShares measurePhotonNoiseShares(const PilotPixels& pilot, const std::vector<double>& photonY,
                                           const std::vector<double>& oddPhotonY, const SampleAllocation& samples,
                                           int uniformSamples);

struct PhotonBalanceInput {
  PhotonNoiseShares shares;
  long pilotPhotons = 0;        // N₀
  double cameraRaysPerPass = 0;  // R_cam
  double pilotPhotonRays = 0;    // the rays of the pilot's N₀ photons
};

struct PhotonBalance {
  long photonsPerPass = 0;
  double photonShareOfNoise = 0;  // Q_ph·N₀/N over Q(N), at the chosen N
  double photonShareOfRays = 0;   // r_ph·N over the pass's rays, at the chosen N
  PhotonNoiseShares shares;       // as measured, at pilotPhotons
  long pilotPhotons = 0;
};

// N* rounded to two significant digits, within [floor, cap]; the cap when nothing was measured
// (no lit pixel, no ray).
PhotonBalance balancePhotons(const PhotonBalanceInput& in, long floor, long cap);

// The plan's bounds on an image's photons per pass: the scene's photons_per_pass at most, a
// hundredth of it (and 1000) at least, so pixels darker than the noise measure's lit ones keep photons.
long photonFloor(long photonsPerPass);

// For the run plan: "image 'hv': 5000 photons per pass (…)".
std::string balanceNote(const std::string& who, const PhotonBalance& b, long photonsPerPass);

}  // namespace lampyris
