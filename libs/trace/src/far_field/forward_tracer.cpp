#include "lampyris/trace/far_field/forward_tracer.h"

#include "far_field/far_field_detector.h"

namespace lampyris {

ForwardTracer::ForwardTracer(const Scene& scene, const EmbreeScene& embree, const FarFieldAccumulator& binning)
    : scene_(scene), embree_(embree), binning_(binning), lights_(scene) {
  walk_.maxBounces = scene.trace.maxBounces;
  if (scene.trace.pathClasses.on) pathVisits_ = scene.trace.pathClasses.maxVisits;
}

namespace {

template <bool kPaths>
ForwardPass traceFarField(const ForwardTracer& t, const PhotonPassSpec& spec) {
  FarFieldDetector<kPaths> far(t.binning(), t.keepsPerSource() ? t.sourceCount() : 0, spec.photons, t.pathVisits());
  PhotonEngine(t.scene(), t.embree(), t.lights(), t.walk()).trace(spec, far);
  return far.finish();
}

}  // namespace

ForwardPass ForwardTracer::tracePass(uint64_t seed, long pass, long photons) const {
  const PhotonPassSpec spec{.seed = seed, .stream = kForwardStream, .pass = pass, .photons = photons};
  return keepsPathClasses() ? traceFarField<true>(*this, spec) : traceFarField<false>(*this, spec);
}

}  // namespace lampyris
