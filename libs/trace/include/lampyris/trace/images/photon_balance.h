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

#include "lampyris/core/cie.h"
#include "lampyris/trace/images/pixel_samples.h"

namespace lampyris {

// What the pilot measured, per lit pixel summed (any common normalisation).
struct PhotonNoiseShares {
  double camera = 0;   // Q_cam: Σ relative variance of a pass's camera part over lit pixels
  double photons = 0;  // Q_ph: the same of its photon part, at the pilot's photons
  long litPixels = 0;
};

// The pilot's samples kept apart (slot = pixel·n + s, n per pixel): each one's Y from the camera
// (direct light, before the photons), its whole Y, and the Y of the odd half of the pilot's
// photon chunks. Per slot the halves' difference d = photons − 2·odd has the variance of the
// slot's photon part, and the pixel mean of d that of the pixel's; from the two, the part of the
// photon noise its samples share (their spheres overlap and meet the same photons) and the part
// each has alone. A pass's photon variance of a pixel with k samples is then
//     V_ph(k) = shared + alone/k,
// and its camera variance the samples' spread less the photons' "alone" part, over k.
struct PilotSlots {
  int samplesPerPixel = 2;                 // ≥ 2
  std::vector<float> cameraY, oddPhotonY;  // per slot, cd/m²
};

// Q_cam and Q_ph over the pilot's lit pixels (imageStatistics' threshold on the pilot's means),
// for the samples per pixel a pass will take, each relative to the pixel's pilot mean; `whole`
// holds each slot's whole XYZ.
PhotonNoiseShares measurePhotonNoiseShares(const PilotSlots& slots, const std::vector<XYZ>& whole,
                                           const SampleAllocation& samples, int uniformSamples);

struct PhotonBalanceInput {
  PhotonNoiseShares shares;
  long pilotPhotons = 0;         // N₀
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

// The plan's bounds on an image's photons per pass: a hundredth of the scene's photons_per_pass
// (and 1000) at least, so pixels darker than the noise measure's lit ones keep photons; the
// scene's photons_per_pass at most. Rays underprice photons whose gathers deposit at many
// points: on a lamp's phantom image under the sun, four times the photons made a pass 2.7 times
// longer where the rays said 1.2. Capped, an error of that kind can only leave a pass with more
// photons than the best, never with more than the file asked for.
long photonFloor(long photonsPerPass);

// For the run plan: "image 'hv': 5000 photons per pass (…)".
std::string balanceNote(const std::string& who, const PhotonBalance& b, long photonsPerPass);

}  // namespace lampyris
