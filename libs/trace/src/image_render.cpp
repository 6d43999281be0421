#include "lampyris/trace/image_render.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "lampyris/core/sobol.h"
#include "lampyris/trace/camera_pass.h"
#include "lampyris/trace/photon_gather.h"

namespace lampyris {

namespace {

constexpr uint64_t kCameraStream = 2;
constexpr int kRowsPerBlock = 8;
constexpr long kPilotPass = 1L << 40;  // the guiding pilot's streams, apart from every pass's
constexpr double kGuideFloor = 0.2;    // the share of photons that stay uniform in direction

// One pass of camera paths and photons into `image` (one XYZ per pixel).
struct PassRunner {
  const Scene& scene;
  const EmbreeScene& embree;
  const ImageCamera& camera;
  const ImageOptions& opt;
  const ImagePlan& plan;
  LightSampler lights;
  SpectralNodes nodes;
  WalkSettings walk;
  uint64_t seed;
  long largestGroup = 0;
  std::vector<DirectionGuide> guides;  // one per light; empty: unguided photons

  PassRunner(const Scene& s, const EmbreeScene& e, const ImageCamera& c, const ImageOptions& o, const ImagePlan& p)
      : scene(s),
        embree(e),
        camera(c),
        opt(o),
        plan(p),
        lights(s),
        nodes(s),
        seed(o.seed + o.streamSalt * 0x9E3779B97F4A7C15ull) {
    walk.maxBounces = o.maxBounces;
  }
  static CameraSettings cameraSettings(const ImageOptions& o, const ImagePlan& p, long pass) {
    CameraSettings cs;
    cs.backward = p.method == ImageMethod::BackwardOnly;
    cs.storePoints = p.photonPass;
    cs.depth = o.backwardDepth;
    cs.walk.maxBounces = o.maxBounces;
    cs.radiusScale = o.radiusScale * radiusShrink(o.radiusAlpha, pass);
    return cs;
  }

  // A pixel's samples of one pass are the first `spp` points of a Sobol sequence under the
  // pass's own Owen scramble: stratified within the pass, independent between passes (so the
  // spread of passes stays an honest noise estimate).
  void traceRow(const CameraTracer& tracer, long pass, int row, std::vector<VisibilityPoint>& points,
                std::vector<XYZ>& image) const {
    const int W = camera.width(), spp = plan.samplesPerPixel;
    const uint64_t pixels = uint64_t(W) * uint64_t(camera.height());
    for (int x = 0; x < W; ++x) {
      const uint32_t pixel = uint32_t(row * W + x);
      const uint32_t scramble = mixBits(seed, uint64_t(pass), pixel);
      for (int s = 0; s < spp; ++s) {
        Rng rng(seed, kCameraStream, ((uint64_t(pass) * pixels + pixel) * uint64_t(spp)) + uint64_t(s));
        PathSampler sampler(uint32_t(s), scramble, rng);
        tracer.tracePath(pixel, 1.0 / spp, sampler, points, image[pixel]);
      }
    }
  }

  void gather(long pass, const std::vector<VisibilityPoint>& points, std::vector<XYZ>& image) {
    if (!plan.photonPass || points.empty()) return;
    largestGroup = std::max(largestGroup, long(points.size()));
    const VisibilityGrid surfaces(points, false);
    const VisibilityGrid volumes = plan.media ? VisibilityGrid(points, true) : VisibilityGrid();
    PhotonGatherInput in{&points, &surfaces, &volumes, guides.empty() ? nullptr : &guides};
    gatherPhotons(scene, embree, lights, nodes, in, seed, pass, opt.photonsPerPass, walk, image);
  }

  // A pilot of its own streams (not counted): one camera pass, up to the visibility-point cap,
  // and one pass of photons, whose usefulness by direction cell guides every later pass's
  // photons. Each rank computes the same pilot, so passes stay reproducible.
  void learnGuides() {
    const CameraTracer tracer(scene, embree, camera, nodes, lights, cameraSettings(opt, plan, 0));
    std::vector<VisibilityPoint> points;
    std::vector<XYZ> ignored(size_t(camera.width()) * size_t(camera.height()));
    for (int first = 0; first < camera.height() && long(points.size()) < opt.maxVisibilityPoints;
         first += kRowsPerBlock) {
      const int rows = std::min(kRowsPerBlock, camera.height() - first);
      std::vector<std::vector<VisibilityPoint>> rowPoints(static_cast<size_t>(rows));
      tbb::parallel_for(0, rows,
                        [&](int r) { traceRow(tracer, kPilotPass, first + r, rowPoints[size_t(r)], ignored); });
      for (auto& rp : rowPoints) points.insert(points.end(), rp.begin(), rp.end());
    }
    if (points.empty()) return;
    const VisibilityGrid surfaces(points, false);
    const VisibilityGrid volumes = plan.media ? VisibilityGrid(points, true) : VisibilityGrid();
    const PhotonGatherInput in{&points, &surfaces, &volumes, nullptr};
    const std::vector<double> use =
        photonUsefulness(scene, embree, lights, nodes, in, seed, kPilotPass, opt.photonsPerPass, walk);
    const size_t cells = size_t(DirectionGuide::kCells);
    for (size_t l = 0; l < lights.size(); ++l)
      guides.emplace_back(std::span<const double>(use).subspan(l * cells, cells), kGuideFloor);
  }

  // Rows in blocks traced in parallel; a group of rows is closed (and its photons traced) when
  // the next row would take it past the visibility-point cap.
  long run(long pass, std::vector<XYZ>& image) {
    if (plan.method == ImageMethod::ForwardOnly) {
      binPhotonsIntoImage(scene, embree, lights, camera, opt.forwardConeDeg, seed, pass, opt.photonsPerPass, walk,
                          image);
      return opt.photonsPerPass;
    }
    const CameraTracer tracer(scene, embree, camera, nodes, lights, cameraSettings(opt, plan, pass));
    long photons = 0;
    std::vector<VisibilityPoint> group;
    const int H = camera.height();
    for (int first = 0; first < H; first += kRowsPerBlock) {
      const int rows = std::min(kRowsPerBlock, H - first);
      std::vector<std::vector<VisibilityPoint>> rowPoints(static_cast<size_t>(rows));
      tbb::parallel_for(0, rows, [&](int r) { traceRow(tracer, pass, first + r, rowPoints[size_t(r)], image); });
      for (auto& rp : rowPoints) {
        if (!group.empty() && long(group.size() + rp.size()) > opt.maxVisibilityPoints) {
          gather(pass, group, image);
          photons += plan.photonPass ? opt.photonsPerPass : 0;
          group.clear();
        }
        group.insert(group.end(), rp.begin(), rp.end());
      }
    }
    if (!group.empty()) {
      gather(pass, group, image);
      photons += plan.photonPass ? opt.photonsPerPass : 0;
    }
    return photons;
  }
};

// An image as a progressive estimate: a pass's tallies travel as X, Y, Z per pixel.
class ImageEstimate final : public ProgressiveEstimate {
 public:
  ImageEstimate(PassRunner& runner, ImageAccumulator& acc) : runner_(runner), acc_(acc), noise_(acc.noise()) {}
  PassTally trace(long pass) override {
    std::vector<XYZ> image(acc_.tallies().sumY.size());
    PassTally t;
    t.photons = runner_.run(pass, image);
    t.values.reserve(3 * image.size());
    for (const XYZ& p : image) t.values.insert(t.values.end(), {p.X, p.Y, p.Z});
    return t;
  }
  void add(const PassTally& pass) override {
    std::vector<XYZ> image(pass.values.size() / 3);
    for (size_t i = 0; i < image.size(); ++i)
      image[i] = XYZ{pass.values[3 * i], pass.values[3 * i + 1], pass.values[3 * i + 2]};
    acc_.add(image, pass.photons);
    noise_ = acc_.noise();
  }
  [[nodiscard]] long passes() const override { return acc_.passes(); }
  [[nodiscard]] long photons() const override { return acc_.photons(); }
  [[nodiscard]] double noise() const override { return noise_; }

 private:
  PassRunner& runner_;
  ImageAccumulator& acc_;
  double noise_;
};

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

DriverOptions driverOptions(const ImageOptions& o) {
  DriverOptions d;
  d.minPasses = o.minPasses;
  d.maxPasses = o.maxPasses;
  d.targetNoise = o.targetNoise;
  d.maxSeconds = o.maxSeconds;
  d.interrupted = o.interrupted;
  d.progress = o.progress;
  d.exchange = o.exchange;
  return d;
}

std::string guideNote(const std::string& image, const Light& light, const DirectionGuide& g, long pilotPhotons) {
  char buf[240];
  if (g.active())
    std::snprintf(buf, sizeof buf,
                  "image '%s': photons of %s guided by a pilot of %ld photons: %.0f %% of them into the %.1f %% of "
                  "directions that reached what the camera sees, %.0f %% spread over all",
                  image.c_str(), light.describe().substr(0, light.describe().find(':')).c_str(), pilotPhotons,
                  100 * (1 - kGuideFloor), 100 * g.areaOfNinetyPercent(), 100 * kGuideFloor);
  else
    std::snprintf(buf, sizeof buf, "image '%s': photons of %s unguided (its pilot photons reached nothing seen)",
                  image.c_str(), light.describe().substr(0, light.describe().find(':')).c_str());
  return buf;
}

}  // namespace

double radiusShrink(double alpha, long pass) {
  double r2 = 1;
  for (long k = 1; k <= pass && alpha < 1; ++k) r2 *= (double(k) + alpha) / double(k + 1);
  return std::sqrt(r2);
}

Status ImageOptions::validate() const {
  if (samplesPerPixel < 0)
    return optionOutOfRange("samples_per_pixel", samplesPerPixel, "≥ 1, or 0 for the plan's choice");
  if (backwardDepth < 1) return optionOutOfRange("backward_depth", backwardDepth, "≥ 1");
  if (!(radiusScale > 0) || !std::isfinite(radiusScale))
    return optionOutOfRange("radius_scale", radiusScale, "a finite number > 0");
  if (!(radiusAlpha > 0 && radiusAlpha <= 1)) return optionOutOfRange("radius_alpha", radiusAlpha, "in (0, 1]");
  if (maxVisibilityPoints < 1) return optionOutOfRange("max_visibility_points", double(maxVisibilityPoints), "≥ 1");
  if (maxBounces < 1) return optionOutOfRange("max_bounces", maxBounces, "≥ 1");
  if (!(forwardConeDeg > 0 && forwardConeDeg < 90))
    return optionOutOfRange("forward_cone_deg", forwardConeDeg, "in (0, 90)");
  return driverOptions(*this).validate();
}

ImageOptions imageOptionsFromScene(const Scene& scene) {
  const TraceSettings& t = scene.trace;
  ImageOptions o;
  // `method: forward` means the far field's forward tracer; images then still follow the plan.
  o.method = t.method == "backward"        ? ImageMethod::BackwardOnly
             : t.method == "bidirectional" ? ImageMethod::Bidirectional
                                           : ImageMethod::Auto;
  o.seed = t.seed;
  o.photonsPerPass = t.photonsPerPass;
  o.minPasses = t.minPasses;
  o.maxPasses = t.maxPasses;
  o.targetNoise = t.targetNoise;
  o.maxSeconds = t.maxSeconds;
  o.backwardDepth = t.backwardDepth;
  o.maxVisibilityPoints = t.maxVisibilityPoints;
  o.maxBounces = t.maxBounces;
  o.samplesPerPixel = int(t.samplesPerPixel);
  o.radiusAlpha = t.radiusAlpha;
  o.guidePhotons = t.guidePhotons;
  return o;
}

Result<ImageResult> renderImage(const Scene& scene, const EmbreeScene& embree, const ImageDetector& image,
                                const IntensityDetector* frame, const ImageOptions& opt) {
  const std::string who = "image '" + image.name + "': ";
  if (auto valid = opt.validate(); !valid) return valid.error().withContext("image '" + image.name + "'");
  LAMPYRIS_ASSIGN_OR_RETURN(const ImageCamera camera, ImageCamera::make(scene, image, frame));
  ImageResult out;
  out.name = image.name;
  out.width = camera.width();
  out.height = camera.height();
  out.pixelMm = camera.orthographic() ? camera.pixelMm() : 0.0;
  out.plan = planImage(scene, embree, image, frame, opt.method);
  choosePixelSamples(out.plan, opt.samplesPerPixel, image.name);
  if (out.plan.method == ImageMethod::ForwardOnly && !camera.orthographic())
    return Error{"", 0, 0,
                 who + "found a perspective camera with the forward-only method, expected an orthographic view"};
  if (opt.photonsPerPass < 1 && (out.plan.photonPass || out.plan.method == ImageMethod::ForwardOnly))
    return Error{"", 0, 0, who + "found photons_per_pass < 1, expected at least 1"};

  const auto t0 = std::chrono::steady_clock::now();
  PassRunner runner(scene, embree, camera, opt, out.plan);
  if (out.plan.photonPass && opt.guidePhotons) {
    runner.learnGuides();
    for (size_t l = 0; l < runner.guides.size(); ++l)
      out.plan.notes.push_back(guideNote(image.name, runner.lights.light(l), runner.guides[l], opt.photonsPerPass));
  }
  const size_t pixels = size_t(out.width) * size_t(out.height);
  ImageAccumulator acc(pixels, camera.pixelAreaM2());
  if (opt.resumeFrom) {
    if (opt.resumeFrom->sumY.size() != pixels)
      return Error{"", 0, 0, who + "the checkpoint holds another pixel count, expected " + std::to_string(pixels)};
    acc.restore(*opt.resumeFrom);
  }
  ImageEstimate estimate(runner, acc);
  DriverOptions d = driverOptions(opt);
  d.afterRound = [&] {
    if (opt.checkpoint) opt.checkpoint(acc.tallies());
    if (opt.afterPass) opt.afterPass(acc.passes(), secondsSince(t0), acc.meanY());
  };
  const DriverSummary s = runProgressive(estimate, d);
  out.passes = s.passes;
  out.photons = s.photons;
  out.passesPerRank = s.passesPerRank;
  out.resumedFromPass = s.resumedFromPass;
  out.noise = s.noise;
  out.reason = s.reason;
  out.seconds = secondsSince(t0);
  out.visibilityPoints = runner.largestGroup;
  out.radiusScaleLast = opt.radiusScale * radiusShrink(opt.radiusAlpha, std::max(0L, s.passes - 1));
  for (long p = 0; p < s.passes; ++p) out.radiusScaleMean += opt.radiusScale * radiusShrink(opt.radiusAlpha, p);
  out.radiusScaleMean /= double(std::max(1L, s.passes));
  acc.fill(out.X, out.Y, out.Z, out.relNoise, out.intensity);
  out.stats = imageStatistics(out.Y);
  return out;
}

}  // namespace lampyris
