#include "lampyris/trace/images/image_render.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "images/image_pass.h"

namespace lampyris {

namespace {

using image_pass::PassRunner;

// An image as a progressive estimate: a pass's tallies travel as X, Y, Z per pixel.
// With path classes (`classes`), a pass's class tally travels after its pixels.
class ImageEstimate final : public ProgressiveEstimate {
 public:
  ImageEstimate(PassRunner& runner, ImageAccumulator& acc, PathClassAccumulator* classes)
      : runner_(runner), acc_(acc), classes_(classes), noise_(acc.noise()) {}
  PassTally trace(long pass) override {
    std::vector<XYZ> image(acc_.tallies().sumY.size());
    PassTally t;
    PathTally classes;
    t.photons = runner_.run(pass, image, classes_ ? &classes : nullptr);
    t.values.reserve(3 * image.size());
    for (const XYZ& p : image) t.values.insert(t.values.end(), {p.X, p.Y, p.Z});
    if (classes_) packPathTally(classes, t.values);
    return t;
  }
  void add(const PassTally& pass) override {
    std::vector<XYZ> image(acc_.tallies().sumY.size());
    for (size_t i = 0; i < image.size(); ++i)
      image[i] = XYZ{pass.values[3 * i], pass.values[3 * i + 1], pass.values[3 * i + 2]};
    acc_.add(image, pass.photons);
    noise_ = acc_.noise();
    if (!classes_) return;
    size_t at = 3 * image.size();
    PathTally classes;
    [[maybe_unused]] const bool read = readPathTally(pass.values, at, classes);
    assert(read && "image pass: its path classes did not travel with its pixels");
    classes_->addPass(classes);
  }
  [[nodiscard]] long passes() const override { return acc_.passes(); }
  [[nodiscard]] long photons() const override { return acc_.photons(); }
  [[nodiscard]] double noise() const override { return noise_; }

 private:
  PassRunner& runner_;
  ImageAccumulator& acc_;
  PathClassAccumulator* classes_;
  double noise_;
};

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

DriverOptions driverOptions(const ImageOptions& o) {
  DriverOptions d;
  d.limits = o.limits;
  d.interrupted = o.interrupted;
  d.progress = o.progress;
  d.exchange = o.exchange;
  return d;
}

// The image's photons per pass: image_photons_per_pass when set, else the pilot's balance, else
// photons_per_pass (forward images; a pilot whose camera left no visibility point), with a note.
void choosePhotons(PassRunner& runner, ImagePlan& plan, const std::string& imageName) {
  const ImageOptions& o = runner.opt;
  const std::string who = "image '" + imageName + "'";
  if (!plan.photonPass && plan.method != ImageMethod::ForwardOnly) return;
  if (o.imagePhotonsPerPass >= 1) {
    runner.photonsPerPass = o.imagePhotonsPerPass;
    plan.notes.push_back(who + ": " + std::to_string(o.imagePhotonsPerPass) +
                         " photons per pass (image_photons_per_pass)");
  } else if (runner.balance) {
    runner.photonsPerPass = runner.balance->photonsPerPass;
    plan.notes.push_back(balanceNote(who, *runner.balance, o.photonsPerPass));
  } else {
    plan.notes.push_back(who + ": " + std::to_string(o.photonsPerPass) + " photons per pass (photons_per_pass" +
                         (plan.method == ImageMethod::ForwardOnly ? ")" : "; the pilot's points met no photon)"));
  }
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
  if (imagePhotonsPerPass < 0)
    return optionOutOfRange("image_photons_per_pass", double(imagePhotonsPerPass), "≥ 1, or 0 for the plan's choice");
  if (maxVisibilityPoints < 1) return optionOutOfRange("max_visibility_points", double(maxVisibilityPoints), "≥ 1");
  if (maxBounces < 1) return optionOutOfRange("max_bounces", maxBounces, "≥ 1");
  if (!(forwardConeDeg > 0 && forwardConeDeg < 90))
    return optionOutOfRange("forward_cone_deg", forwardConeDeg, "in (0, 90)");
  return limits.validate();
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
  o.imagePhotonsPerPass = t.imagePhotonsPerPass;
  o.limits = {t.minPasses, t.maxPasses, t.targetNoise, t.maxSeconds};
  o.backwardDepth = t.backwardDepth;
  o.maxVisibilityPoints = t.maxVisibilityPoints;
  o.maxBounces = t.maxBounces;
  o.samplesPerPixel = int(t.samplesPerPixel);
  o.radiusAlpha = t.radiusAlpha;
  o.guidePhotons = t.guidePhotons;
  o.adaptiveSampling = t.adaptiveSampling;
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
  runner.wantsBalance = true;
  runner.runPilot();
  choosePhotons(runner, out.plan, image.name);
  for (size_t l = 0; l < runner.guides.size(); ++l)
    out.plan.notes.push_back(image_pass::guideNote("image '" + image.name + "'", runner.lights.light(l),
                                                   runner.guides[l], opt.photonsPerPass));
  if (!runner.samples.perPixel.empty())
    out.plan.notes.push_back(image_pass::allocationNote("image '" + image.name + "'", runner));
  const size_t pixels = size_t(out.width) * size_t(out.height);
  ImageAccumulator acc(pixels, camera.pixelAreaM2());
  acc.setSamplesPerPixel(runner.samples.perPixel);
  if (opt.resumeFrom) {
    if (opt.resumeFrom->sumY.size() != pixels)
      return Error{"", 0, 0, who + "the checkpoint holds another pixel count, expected " + std::to_string(pixels)};
    if (opt.resumeFrom->samplesPerPixel != runner.samples.perPixel)
      return Error{"", 0, 0,
                   who + "the checkpoint was traced with other samples per pixel, expected the same to resume"};
    acc.restore(*opt.resumeFrom);
  }
  PathClassAccumulator ownClasses;
  PathClassAccumulator* classes = nullptr;
  if (scene.trace.pathClasses.on) classes = opt.pathClasses ? opt.pathClasses : &ownClasses;
  if (classes && classes->passes() != acc.passes())
    return Error{"", 0, 0,
                 who + "the path classes hold " + std::to_string(classes->passes()) + " passes, expected " +
                     std::to_string(acc.passes()) + " as the checkpoint"};
  ImageEstimate estimate(runner, acc, classes);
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
  out.photonBalance = runner.balance;
  out.photonsPerPass = out.plan.photonPass || out.plan.method == ImageMethod::ForwardOnly ? runner.photonsPerPass : 0;
  out.radiusScaleLast = opt.radiusScale * radiusShrink(opt.radiusAlpha, std::max(0L, s.passes - 1));
  for (long p = 0; p < s.passes; ++p) out.radiusScaleMean += opt.radiusScale * radiusShrink(opt.radiusAlpha, p);
  out.radiusScaleMean /= double(std::max(1L, s.passes));
  out.pointRadiusMeanMm = runner.radii.meanMm();
  out.pointRadiusP95Mm = runner.radii.quantileMm(0.95);
  acc.fill(out.X, out.Y, out.Z, out.relNoise, out.intensity);
  out.noiseDof = acc.noiseDof();
  out.stats = imageStatistics(out.Y);
  out.samplesPerPixel = runner.samples.perPixel;
  out.pilotSamples = runner.pilotSamples;
  if (classes) {
    out.pathClasses = pathClassReport(*classes, scene, false);
    out.pathClasses->measure = PathClassReport::Measure::ImageLuminance;
    out.pathClasses->cdPerImageLuminance = double(pixels) * camera.pixelAreaM2() * (camera.orthographic() ? 1 : 0);
  }
  return out;
}

}  // namespace lampyris
