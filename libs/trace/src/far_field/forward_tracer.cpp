#include "lampyris/trace/far_field/forward_tracer.h"

#include <cassert>

#include "far_field/far_field_detector.h"

namespace lampyris {

ForwardTracer::ForwardTracer(const Scene& scene, const EmbreeScene& embree, const FarFieldAccumulator& binning)
    : scene_(scene), embree_(embree), binning_(binning), lights_(scene) {
  walk_.maxBounces = scene.trace.maxBounces;
  if (scene.trace.pathClasses.on) pathVisits_ = scene.trace.pathClasses.maxVisits;
}

void ForwardTracer::keepPerSource(bool keep) {
  std::vector<uint32_t> identity(lights_.size());
  for (size_t i = 0; i < identity.size(); ++i) identity[i] = uint32_t(i);
  if (keep && lights_.size() > 1)
    keepPerGroup(std::move(identity), lights_.size());
  else
    keepPerGroup({}, 0);
}

void ForwardTracer::keepPerGroup(std::vector<uint32_t> groupOfSource, size_t groups) {
  assert((groups == 0 || groupOfSource.size() == lights_.size()) && "forward tracer: one group per source");
  groupOf_ = std::move(groupOfSource);
  groups_ = groups;
}

namespace {

template <bool kPaths>
ForwardPass traceFarField(const ForwardTracer& t, const PhotonPassSpec& spec) {
  FarFieldDetector<kPaths> far(t.binning(), t.talliesKeptApart(), t.groupOfSource(), spec.photons, t.pathVisits());
  PhotonEngine(t.scene(), t.embree(), t.lights(), t.walk()).trace(spec, far);
  return far.finish();
}

}  // namespace

ForwardPass ForwardTracer::tracePass(uint64_t seed, long pass, long photons) const {
  const PhotonPassSpec spec{.seed = seed, .stream = kForwardStream, .pass = pass, .photons = photons};
  return keepsPathClasses() ? traceFarField<true>(*this, spec) : traceFarField<false>(*this, spec);
}

}  // namespace lampyris
