#pragma once
// Every random stream the tracer draws from, in one place: Rng(seed, stream, index) names a
// stream by its number, so two kinds of path must never share one. An estimate's pass p uses
// indices p·N + i of its stream; pilots use indices past every pass's (kPilotPass).
#include <cstdint>

namespace lampyris {

constexpr uint64_t kForwardStream = 1;      // forward photons: far field, receivers, part irradiance
constexpr uint64_t kCameraStream = 2;       // camera paths of images and bidirectional receivers
constexpr uint64_t kImagePhotonStream = 3;  // the photons of a camera pass (gather, forward images)
constexpr uint64_t kPilotCameraStream = 5;  // the image pilot's camera paths
constexpr uint64_t kProbeStream = 99;       // the run plan's probe of visibility points
// (the tolerance study's kToleranceStream = 19 lives with the study, in the run library)

// Pilots draw from pass kPilotPass of their stream, past any pass a run reaches.
constexpr long kPilotPass = 1L << 40;

}  // namespace lampyris
