#include "images/image_pass.h"

#include <algorithm>
#include <cmath>

#include "lampyris/core/sobol.h"
#include "lampyris/trace/images/photon_gather.h"

namespace lampyris::image_pass {

namespace {
constexpr double kRadiusBinFloorMm = 1e-6, kRadiusBinRatio = 1.01;
constexpr size_t kRadiusBins = 4096;  // up to 1e-6·1.01^4096 ≈ 5e11 mm
}  // namespace

void RadiusTally::add(const std::vector<VisibilityPoint>& points) {
  if (bins.empty()) bins.assign(kRadiusBins, 0);
  const double perBin = 1 / std::log(kRadiusBinRatio);
  for (const VisibilityPoint& vp : points) {
    const double r = double(vp.radius);
    sumMm += r;
    ++count;
    const double b = std::floor(std::log(std::max(r, kRadiusBinFloorMm) / kRadiusBinFloorMm) * perBin);
    ++bins[std::min(kRadiusBins - 1, size_t(std::max(0.0, b)))];
  }
}

double RadiusTally::quantileMm(double q) const {
  if (count == 0) return 0;
  const double want = q * double(count);
  long below = 0;
  for (size_t b = 0; b < bins.size(); ++b) {
    below += bins[b];
    if (double(below) >= want) return kRadiusBinFloorMm * std::pow(kRadiusBinRatio, double(b + 1));
  }
  return kRadiusBinFloorMm * std::pow(kRadiusBinRatio, double(bins.size()));
}

PassRunner::PassRunner(const Scene& s, const EmbreeScene& e, const ImageCamera& c, const ImageOptions& o,
                       const ImagePlan& p)
    : scene(s),
      embree(e),
      camera(c),
      opt(o),
      plan(p),
      lights(s),
      nodes(s),
      seed(o.seed + o.streamSalt * 0x9E3779B97F4A7C15ull),
      photonsPerPass(o.photonsPerPass) {
  walk.maxBounces = o.maxBounces;
}

CameraSettings PassRunner::cameraSettings(long pass) const {
  CameraSettings cs;
  cs.backward = plan.method == ImageMethod::BackwardOnly;
  cs.storePoints = plan.photonPass;
  cs.depth = opt.backwardDepth;
  cs.walk.maxBounces = opt.maxBounces;
  cs.radiusScale = opt.radiusScale * radiusShrink(opt.radiusAlpha, pass);
  if (scene.trace.pathClasses.on) cs.pathVisits = scene.trace.pathClasses.maxVisits;
  return cs;
}

// A pixel's n samples of one pass are the first n points of a Sobol sequence under the pass's
// own Owen scramble: stratified within the pass, independent between passes (so the spread of
// passes stays an honest noise estimate). n is the allocation's (a fixed number per pixel).
void PassRunner::traceRow(const CameraTracer& tracer, long pass, int row, std::vector<VisibilityPoint>& points,
                          std::vector<XYZ>& image, CameraPathClasses* classes) const {
  const int W = camera.width();
  for (int x = 0; x < W; ++x) {
    const uint32_t pixel = uint32_t(row * W + x);
    const uint32_t scramble = mixBits(seed, uint64_t(pass), pixel);
    const int n = samples.at(pixel, plan.samplesPerPixel);
    const uint64_t first = (uint64_t(pass) * uint64_t(pixels()) + pixel) << kSampleBits;
    for (int s = 0; s < n; ++s) {
      Rng rng(seed, kCameraStream, first + uint64_t(s));
      PathSampler sampler(uint32_t(s), scramble, rng);
      tracer.tracePath(pixel, 1.0 / n, sampler, points, image[pixel], CameraTracer::kTallyIsPixel, classes);
    }
  }
}

// A receiver's photons run even when its paths stored no point (a mirror may still light it),
// and bin it in the first group only (each group traces the whole pass's photons again).
long PassRunner::gather(long pass, const std::vector<VisibilityPoint>& points, bool firstGroup, std::vector<XYZ>& image,
                        const std::vector<PathClass>* pointClasses, PathTally* classes) {
  const bool bins = receivers && firstGroup;
  if (!plan.photonPass || (points.empty() && !bins)) return 0;
  largestGroup = std::max(largestGroup, long(points.size()));
  radii.add(points);
  const VisibilityGrid surfaces(points, false);
  const VisibilityGrid volumes = plan.media ? VisibilityGrid(points, true) : VisibilityGrid();
  PhotonGatherInput in{&points, &surfaces, &volumes, guides.empty() ? nullptr : &guides, bins ? receivers : nullptr};
  if (pointClasses && classes) {
    in.pointClasses = pointClasses;
    in.pathVisits = scene.trace.pathClasses.maxVisits;
    in.imageWidth = camera.width();
    in.imagePixels = double(pixels());
  }
  gatherPhotons(scene, embree, lights, nodes, in, seed, pass, photonsPerPass, walk, image, classes);
  return photonsPerPass;
}

void PassRunner::traceRows(long pass, std::vector<XYZ>& image, bool withClasses,
                           const std::function<void(std::vector<VisibilityPoint>&, CameraPathClasses*)>& take) const {
  const CameraTracer tracer(scene, embree, camera, nodes, lights, cameraSettings(pass));
  struct Row {
    std::vector<VisibilityPoint> points;
    CameraPathClasses classes;
  };
  traceRowBlocks<Row>(
      camera.height(),
      [&](int row, Row& out) { traceRow(tracer, pass, row, out.points, image, withClasses ? &out.classes : nullptr); },
      [&](Row& out) { take(out.points, withClasses ? &out.classes : nullptr); });
}

void PassRunner::traceCamera(long pass, std::vector<XYZ>& image, std::vector<VisibilityPoint>& points) const {
  traceRows(pass, image, false, [&](std::vector<VisibilityPoint>& rp, CameraPathClasses*) {
    points.insert(points.end(), rp.begin(), rp.end());
  });
}

// A group of rows is closed (and its photons traced) when the next row would take it past the
// visibility-point cap.
long PassRunner::run(long pass, std::vector<XYZ>& image, PathTally* classes) {
  if (plan.method == ImageMethod::ForwardOnly) {
    binPhotonsIntoImage(scene, embree, lights, camera, opt.forwardConeDeg, seed, pass, photonsPerPass, walk, image,
                        classes, scene.trace.pathClasses.on ? scene.trace.pathClasses.maxVisits : 0);
    return photonsPerPass;
  }
  long photons = 0;
  std::vector<VisibilityPoint> group;
  std::vector<PathClass> groupClasses;  // with `classes`: the camera side of each point
  traceRows(pass, image, classes != nullptr, [&](std::vector<VisibilityPoint>& rp, CameraPathClasses* rc) {
    if (!group.empty() && long(group.size() + rp.size()) > opt.maxVisibilityPoints) {
      photons += gather(pass, group, photons == 0, image, &groupClasses, classes);
      group.clear();
      groupClasses.clear();
    }
    group.insert(group.end(), rp.begin(), rp.end());
    if (!rc) return;
    groupClasses.insert(groupClasses.end(), rc->points.begin(), rc->points.end());
    for (const auto& [key, flux] : rc->tally) (*classes)[key] += flux;
  });
  photons += gather(pass, group, photons == 0, image, &groupClasses, classes);
  return photons;
}

}  // namespace lampyris::image_pass
