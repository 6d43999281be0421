#include "lampyris/trace/far_field/forward_and_receivers.h"

#include <algorithm>
#include <cassert>

#include "far_field/far_field_detector.h"
#include "receivers/receiver_detector.h"

namespace lampyris {

namespace {

template <bool kPaths>
std::pair<ForwardPass, IlluminancePass> traceBoth(const ForwardTracer& t, const IlluminanceTracer& r,
                                                  const PhotonPassSpec& spec) {
  FarFieldDetector<kPaths> far(t.binning(), t.talliesKeptApart(), t.groupOfSource(), spec.photons, t.pathVisits());
  ReceiverDetector receivers(r, spec.photons);
  PhotonEngine(t.scene(), t.embree(), t.lights(), t.walk()).trace(spec, far, receivers);
  return {far.finish(), receivers.finish()};
}

}  // namespace

std::pair<ForwardPass, IlluminancePass> traceForwardAndReceivers(const ForwardTracer& far,
                                                                 const IlluminanceTracer& receivers, uint64_t seed,
                                                                 long pass, long photons) {
  assert(&far.scene() == &receivers.scene() && &far.embree() == &receivers.embree());
  if (!receivers.tracesPhotons()) return {far.tracePass(seed, pass, photons), receivers.tracePass(seed, pass, photons)};
  const PhotonPassSpec spec{.seed = seed, .stream = kForwardStream, .pass = pass, .photons = photons};
  return far.keepsPathClasses() ? traceBoth<true>(far, receivers, spec) : traceBoth<false>(far, receivers, spec);
}

ForwardAndReceiversEstimate::ForwardAndReceiversEstimate(FarFieldEstimate& far, IlluminanceEstimate& receivers)
    : far_(far), receivers_(receivers) {
  assert(far.seed() == receivers.seed() && far.photonsPerPass() == receivers.photonsPerPass());
}

PassTally ForwardAndReceiversEstimate::trace(long pass) {
  auto [farPass, receiverPass] =
      traceForwardAndReceivers(far_.tracer(), receivers_.tracer(), far_.seed(), pass, far_.photonsPerPass());
  const PassTally f = far_.pack(farPass);
  const PassTally r = receivers_.pack(std::move(receiverPass), pass);
  PassTally t;
  t.photons = f.photons;
  t.values.reserve(1 + f.values.size() + r.values.size());
  t.values.push_back(double(f.values.size()));
  t.values.insert(t.values.end(), f.values.begin(), f.values.end());
  t.values.push_back(double(r.photons));
  t.values.insert(t.values.end(), r.values.begin(), r.values.end());
  return t;
}

void ForwardAndReceiversEstimate::add(const PassTally& pass) {
  const auto farEnd = pass.values.begin() + 1 + ptrdiff_t(pass.values[0]);
  far_.add(PassTally{std::vector<double>(pass.values.begin() + 1, farEnd), pass.photons});
  receivers_.add(PassTally{std::vector<double>(farEnd + 1, pass.values.end()), long(*farEnd)});
}

double ForwardAndReceiversEstimate::noise() const { return std::max(far_.noise(), receivers_.noise()); }

}  // namespace lampyris
