#include "lampyris/trace/image_render.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "lampyris/trace/camera_pass.h"
#include "lampyris/trace/photon_gather.h"

namespace lampyris {

namespace {

constexpr uint64_t kCameraStream = 2;
constexpr int kRowsPerBlock = 8;

// Per-pixel sums over passes, and the per-pass intensity totals: the ImageTallies a
// checkpoint holds, so saving and restoring is a copy.
class ImageAccumulator {
 public:
  ImageAccumulator(size_t pixels, double pixelAreaM2) : areaM2_(pixelAreaM2) {
    t_.sumX.assign(pixels, 0); t_.sumY = t_.sumZ = t_.sumYY = t_.sumX;
  }
  [[nodiscard]] const ImageTallies& tallies() const { return t_; }
  void restore(const ImageTallies& t) { t_ = t; }
  void add(const std::vector<XYZ>& pass, long photons) {
    XYZ total;
    for (size_t i = 0; i < pass.size(); ++i) {
      assert(isFinite(pass[i]) && "image: a NaN or Inf reached a pixel of a pass (camera or photon pass)");
      t_.sumX[i] += pass[i].X; t_.sumY[i] += pass[i].Y; t_.sumZ[i] += pass[i].Z;
      t_.sumYY[i] += pass[i].Y * pass[i].Y;
      total += pass[i];
    }
    total = total * areaM2_;
    t_.sumI += total;
    t_.sumII += XYZ{total.X * total.X, total.Y * total.Y, total.Z * total.Z};
    t_.photons += photons;
    ++t_.passes;
  }
  [[nodiscard]] long passes() const { return t_.passes; }
  [[nodiscard]] long photons() const { return t_.photons; }
  [[nodiscard]] std::vector<double> mean(const std::vector<double>& sum) const {
    std::vector<double> m(sum.size());
    for (size_t i = 0; i < sum.size(); ++i) m[i] = sum[i] / double(std::max(1L, t_.passes));
    return m;
  }
  [[nodiscard]] std::vector<double> meanY() const { return mean(t_.sumY); }
  [[nodiscard]] std::vector<double> relNoise() const {
    std::vector<double> r(t_.sumY.size(), 0.0);
    if (t_.passes < 2) return r;
    const double n = double(t_.passes);
    for (size_t i = 0; i < r.size(); ++i) {
      const double m = t_.sumY[i] / n;
      if (!(m > 0)) continue;
      const double var = std::max(0.0, (t_.sumYY[i] - n * m * m) / (n - 1));
      r[i] = std::sqrt(var / n) / m;
    }
    return r;
  }
  void fill(ImageResult& out) const {
    out.X = mean(t_.sumX);
    out.Y = mean(t_.sumY);
    out.Z = mean(t_.sumZ);
    out.relNoise = relNoise();
    out.photons = t_.photons;
    const double n = double(std::max(1L, t_.passes));
    auto meanAndError = [&](double sum, double sum2, double* mean, double* sigma) {
      *mean = sum / n;
      *sigma = t_.passes > 1 ? std::sqrt(std::max(0.0, (sum2 - n * *mean * *mean) / (n - 1)) / n) : 0.0;
    };
    meanAndError(t_.sumI.Y, t_.sumII.Y, &out.intensity.cd, &out.intensity.sigma);
    meanAndError(t_.sumI.X, t_.sumII.X, &out.intensity.X, &out.intensity.sigmaX);
    meanAndError(t_.sumI.Z, t_.sumII.Z, &out.intensity.Z, &out.intensity.sigmaZ);
  }

 private:
  ImageTallies t_;
  double areaM2_ = 0;
};

bool anyScatteringMedium(const Scene& scene) {
  for (const auto& m : scene.materials) if (m->medium.scatters()) return true;
  return false;
}

// Can light reach a surface after an interaction? Not when the only parts that do not absorb
// are one flat surface (it cannot light itself) and there is no medium.
bool indirectLightPossible(const Scene& scene) {
  int lit = 0;
  bool flat = true;
  for (const auto& part : scene.parts) {
    bool any = false;
    Vec3d n0{};
    for (size_t t = 0; t < part.triangles.size(); ++t) {
      if (scene.materials[part.triangleMaterial[t]]->absorbs()) continue;
      any = true;
      const auto& tri = part.triangles[t];
      const Vec3d n = normalize(cross(part.positions[tri[1]] - part.positions[tri[0]], part.positions[tri[2]] - part.positions[tri[0]]));
      if (length(n0) == 0) n0 = n;
      else if (dot(n, n0) < 1 - 1e-9) flat = false;
    }
    lit += any;
  }
  return lit > 1 || (lit == 1 && !flat) || anyScatteringMedium(scene);
}

long probeVisibilityPoints(const Scene& scene, const EmbreeScene& embree, const ImageCamera& camera) {
  Emitter emitter(scene);
  SpectralNodes nodes(scene);
  SourceLight light(scene, emitter);
  CameraSettings cs;
  cs.depth = std::max(1, scene.trace.backwardDepth);
  cs.maxBounces = std::min(scene.trace.maxBounces, 64);
  CameraTracer tracer(scene, embree, camera, nodes, light, cs);
  std::vector<VisibilityPoint> points;
  const int step = std::max(1, std::max(camera.width(), camera.height()) / 64);
  for (int y = 0; y < camera.height(); y += step)
    for (int x = 0; x < camera.width(); x += step) {
      Rng rng(scene.trace.seed, 99, uint64_t(y) * uint64_t(camera.width()) + uint64_t(x));
      XYZ ignored;
      const size_t before = points.size();
      tracer.tracePath(uint32_t(y * camera.width() + x), rng, points, ignored);
      if (points.size() > before) return long(points.size());
    }
  return long(points.size());
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::string toString(ImageMethod m) {
  switch (m) {
    case ImageMethod::Auto: return "auto";
    case ImageMethod::Bidirectional: return "bidirectional";
    case ImageMethod::BackwardOnly: return "backward";
    case ImageMethod::ForwardOnly: return "forward";
  }
  return "unknown";
}

Result<ImageMethod> imageMethodFromString(const std::string& s) {
  for (ImageMethod m : {ImageMethod::Auto, ImageMethod::Bidirectional, ImageMethod::BackwardOnly, ImageMethod::ForwardOnly})
    if (toString(m) == s) return m;
  return Error{"", 0, 0, "found image method '" + s + "', expected auto, bidirectional, backward or forward"};
}

ImageOptions imageOptionsFromScene(const Scene& scene) {
  const TraceSettings& t = scene.trace;
  ImageOptions o;
  // `method: forward` means the far field's forward tracer; images then still follow the plan.
  o.method = t.method == "backward" ? ImageMethod::BackwardOnly
             : t.method == "bidirectional" ? ImageMethod::Bidirectional : ImageMethod::Auto;
  o.seed = t.seed;
  o.photonsPerPass = t.photonsPerPass;
  o.minPasses = t.minPasses;
  o.maxPasses = t.maxPasses;
  o.targetNoise = t.targetNoise;
  o.maxSeconds = t.maxSeconds;
  o.backwardDepth = t.backwardDepth;
  o.maxVisibilityPoints = t.maxVisibilityPoints;
  o.maxBounces = t.maxBounces;
  return o;
}

ImageStats imageStatistics(const std::vector<double>& Y) {
  ImageStats s;
  if (Y.empty()) return s;
  std::vector<double> sorted(Y);
  std::sort(sorted.begin(), sorted.end());
  s.maxCdM2 = sorted.back();
  double all = 0;
  for (double y : Y) all += y;
  s.meanAllCdM2 = all / double(Y.size());
  const double p995 = sorted[std::min(sorted.size() - 1, size_t(0.995 * double(sorted.size())))];
  s.litThresholdCdM2 = 0.05 * p995;
  if (!(p995 > 0)) return s;
  double sum = 0, mn = INFINITY;
  for (double y : Y)
    if (y >= s.litThresholdCdM2) { sum += y; mn = std::min(mn, y); ++s.litPixels; }
  s.meanCdM2 = sum / double(s.litPixels);
  s.uniformityMinMax = s.maxCdM2 > 0 ? mn / s.maxCdM2 : 0;
  s.uniformityMinMean = s.meanCdM2 > 0 ? mn / s.meanCdM2 : 0;
  return s;
}

double imageNoise(const std::vector<double>& Y, const std::vector<double>& relNoise) {
  const ImageStats s = imageStatistics(Y);
  if (s.litPixels == 0) return INFINITY;
  double sum2 = 0;
  long n = 0;
  for (size_t i = 0; i < Y.size(); ++i)
    if (Y[i] >= s.litThresholdCdM2 && Y[i] > 0) { sum2 += relNoise[i] * relNoise[i]; ++n; }
  return n > 0 ? std::sqrt(sum2 / double(n)) : double(INFINITY);
}

ImagePlan planImage(const Scene& scene, const EmbreeScene& embree, const ImageDetector& image,
                    const IntensityDetector* frame, ImageMethod requested) {
  ImagePlan p;
  p.media = anyScatteringMedium(scene);
  const std::string who = "image '" + image.name + "': ";
  switch (requested) {
    case ImageMethod::ForwardOnly:
      p.method = requested;
      p.notes.push_back(who + "forward photons binned into pixels");
      break;
    case ImageMethod::BackwardOnly:
      p.method = requested;
      p.notes.push_back(who + "plain backward path tracing (shadow rays, dies hit by the paths)");
      break;
    case ImageMethod::Bidirectional:
      p.method = requested;
      p.photonPass = true;
      p.notes.push_back(who + "bidirectional: camera pass with visibility points, photon pass");
      break;
    case ImageMethod::Auto: {
      auto camera = ImageCamera::make(scene, image, frame);
      const long seen = camera ? probeVisibilityPoints(scene, embree, *camera) : 0;
      if (seen == 0) {
        p.method = ImageMethod::BackwardOnly;
        p.notes.push_back(who + "the camera sees only specular surfaces: plain backward tracing to the dies, no photon pass");
      } else if (!indirectLightPossible(scene)) {
        p.method = ImageMethod::BackwardOnly;
        p.notes.push_back(who + "what the camera sees is lit only directly: shadow rays alone, no photon pass");
      } else {
        p.method = ImageMethod::Bidirectional;
        p.photonPass = true;
        p.notes.push_back(who + "bidirectional: camera pass with visibility points, photon pass");
      }
      break;
    }
  }
  if (p.method != ImageMethod::ForwardOnly)
    p.notes.push_back(who + (p.media && p.photonPass ? "volume visibility points in scattering media" : "no volume estimate"));
  return p;
}

namespace {

// One pass of camera paths and photons into `image` (one XYZ per pixel).
struct PassRunner {
  const Scene& scene;
  const EmbreeScene& embree;
  const ImageCamera& camera;
  const ImageOptions& opt;
  const ImagePlan& plan;
  Emitter emitter;
  SpectralNodes nodes;
  SourceLight light;
  CameraTracer tracer;
  WalkSettings walk;
  uint64_t seed;
  long largestGroup = 0;

  PassRunner(const Scene& s, const EmbreeScene& e, const ImageCamera& c, const ImageOptions& o, const ImagePlan& p)
      : scene(s), embree(e), camera(c), opt(o), plan(p), emitter(s), nodes(s), light(s, emitter),
        tracer(s, e, c, nodes, light, cameraSettings(o, p)),
        seed(o.seed + o.streamSalt * 0x9E3779B97F4A7C15ull) {
    walk.maxBounces = o.maxBounces;
  }
  static CameraSettings cameraSettings(const ImageOptions& o, const ImagePlan& p) {
    CameraSettings cs;
    cs.backward = p.method == ImageMethod::BackwardOnly;
    cs.storePoints = p.photonPass;
    cs.depth = o.backwardDepth;
    cs.maxBounces = o.maxBounces;
    cs.samplesPerPixel = o.samplesPerPixel;
    cs.radiusScale = o.radiusScale;
    return cs;
  }

  void traceRow(long pass, int row, std::vector<VisibilityPoint>& points, std::vector<XYZ>& image) const {
    const int W = camera.width(), spp = std::max(1, opt.samplesPerPixel);
    const uint64_t pixels = uint64_t(W) * uint64_t(camera.height());
    for (int x = 0; x < W; ++x) {
      const uint32_t pixel = uint32_t(row * W + x);
      for (int s = 0; s < spp; ++s) {
        Rng rng(seed, kCameraStream, ((uint64_t(pass) * pixels + pixel) * uint64_t(spp)) + uint64_t(s));
        tracer.tracePath(pixel, rng, points, image[pixel]);
      }
    }
  }

  void gather(long pass, const std::vector<VisibilityPoint>& points, std::vector<XYZ>& image) {
    if (!plan.photonPass || points.empty()) return;
    largestGroup = std::max(largestGroup, long(points.size()));
    const VisibilityGrid surfaces(points, false);
    const VisibilityGrid volumes = plan.media ? VisibilityGrid(points, true) : VisibilityGrid();
    PhotonGatherInput in{&points, &surfaces, &volumes};
    gatherPhotons(scene, embree, emitter, nodes, in, seed, pass, opt.photonsPerPass, walk, image);
  }

  // Rows in blocks traced in parallel; a group of rows is closed (and its photons traced) when
  // the next row would take it past the visibility-point cap.
  long run(long pass, std::vector<XYZ>& image) {
    if (plan.method == ImageMethod::ForwardOnly) {
      binPhotonsIntoImage(scene, embree, emitter, camera, opt.forwardConeDeg, seed, pass, opt.photonsPerPass, walk, image);
      return opt.photonsPerPass;
    }
    long photons = 0;
    std::vector<VisibilityPoint> group;
    const int H = camera.height();
    for (int first = 0; first < H; first += kRowsPerBlock) {
      const int rows = std::min(kRowsPerBlock, H - first);
      std::vector<std::vector<VisibilityPoint>> rowPoints(static_cast<size_t>(rows));
      tbb::parallel_for(0, rows, [&](int r) { traceRow(pass, first + r, rowPoints[size_t(r)], image); });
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

}  // namespace

Result<ImageResult> renderImage(const Scene& scene, const EmbreeScene& embree, const ImageDetector& image,
                                const IntensityDetector* frame, const ImageOptions& opt) {
  auto camera = ImageCamera::make(scene, image, frame);
  if (!camera) return camera.error();
  ImageResult out;
  out.name = image.name;
  out.width = camera->width();
  out.height = camera->height();
  out.pixelMm = camera->orthographic() ? camera->pixelMm() : 0.0;
  out.plan = planImage(scene, embree, image, frame, opt.method);
  if (out.plan.method == ImageMethod::ForwardOnly && !camera->orthographic())
    return Error{"", 0, 0, "image '" + image.name + "': found a perspective camera with the forward-only method, expected an orthographic view"};
  if (opt.photonsPerPass < 1 && (out.plan.photonPass || out.plan.method == ImageMethod::ForwardOnly))
    return Error{"", 0, 0, "image '" + image.name + "': found photons_per_pass < 1, expected at least 1"};

  const auto t0 = std::chrono::steady_clock::now();
  PassRunner runner(scene, embree, *camera, opt, out.plan);
  const size_t pixels = size_t(out.width) * size_t(out.height);
  ImageAccumulator acc(pixels, camera->pixelAreaM2());
  const bool shared = opt.ranks > 1 && opt.allGather;
  out.passesPerRank.assign(size_t(shared ? opt.ranks : 1), 0);
  if (opt.resumeFrom) {
    if (opt.resumeFrom->sumY.size() != pixels)
      return Error{"", 0, 0, "image '" + image.name + "': the checkpoint holds another pixel count, expected " + std::to_string(pixels)};
    acc.restore(*opt.resumeFrom);
    out.resumedFromPass = acc.passes();
  }
  double roundSeconds = 0, elapsed = 0;  // elapsed: the slowest rank's, so all decide alike
  // A resumed image that had reached its target when it was saved traces no pass more.
  auto noiseOf = [&](const std::vector<double>& meanY) { return acc.passes() > 1 ? imageNoise(meanY, acc.relNoise()) : double(INFINITY); };
  out.noise = noiseOf(acc.meanY());
  auto reachedTarget = [&] { return acc.passes() >= std::max(1L, opt.minPasses) && out.noise <= opt.targetNoise; };
  while (true) {
    if (reachedTarget()) { out.reason = StopReason::NoiseTarget; break; }
    if (acc.passes() >= opt.maxPasses) { out.reason = StopReason::PassLimit; break; }
    if (!shared && opt.interrupted && opt.interrupted()) { out.reason = StopReason::Interrupted; break; }
    if (!shared) elapsed = seconds(t0);
    if (acc.passes() >= opt.minPasses && elapsed + roundSeconds > opt.maxSeconds) { out.reason = StopReason::TimeLimit; break; }
    const double start = elapsed;
    const long mine = acc.passes() + (shared ? opt.rank : 0);
    std::vector<XYZ> pass(pixels);
    const long photons = mine < opt.maxPasses ? runner.run(mine, pass) : -1;  // −1: no pass this round
    bool interrupted = false;
    if (!shared) {
      acc.add(pass, photons);
      ++out.passesPerRank[0];
      elapsed = seconds(t0);
    } else {
      // Each rank's pass as X, Y, Z per pixel, then its photons, its clock and its stop flag.
      std::vector<double> packed(3 * pixels + 3);
      for (size_t i = 0; i < pixels; ++i) { packed[3 * i] = pass[i].X; packed[3 * i + 1] = pass[i].Y; packed[3 * i + 2] = pass[i].Z; }
      packed[3 * pixels] = double(photons);
      packed[3 * pixels + 1] = seconds(t0);
      packed[3 * pixels + 2] = opt.interrupted && opt.interrupted() ? 1 : 0;
      const auto all = opt.allGather(packed);
      for (size_t r = 0; r < all.size(); ++r) {
        const std::vector<double>& theirs = all[r];
        elapsed = std::max(elapsed, theirs[3 * pixels + 1]);
        interrupted = interrupted || theirs[3 * pixels + 2] != 0;
        if (theirs[3 * pixels] < 0) continue;
        ++out.passesPerRank[r];
        for (size_t i = 0; i < pixels; ++i) pass[i] = XYZ{theirs[3 * i], theirs[3 * i + 1], theirs[3 * i + 2]};
        acc.add(pass, long(theirs[3 * pixels]));
      }
    }
    roundSeconds = elapsed - start;
    if (opt.checkpoint) opt.checkpoint(acc.tallies());
    const std::vector<double> meanY = acc.meanY();
    out.noise = noiseOf(meanY);
    if (opt.afterPass) opt.afterPass(acc.passes(), elapsed, meanY);
    if (opt.showProgress) {
      std::fprintf(stderr, "\r\033[Kimage %s: pass %ld, %.3g photons, noise %.2f%% (target %.2f%%), %.0f s, ~%.0f s left",
                   image.name.c_str(), acc.passes(), double(acc.photons()), out.noise * 100, opt.targetNoise * 100, elapsed,
                   secondsLeftToTarget(out.noise, opt.targetNoise, elapsed, opt.maxSeconds));
      std::fflush(stderr);
    }
    if (interrupted && !reachedTarget()) { out.reason = StopReason::Interrupted; break; }
  }
  if (opt.showProgress) std::fprintf(stderr, "\n");
  out.passes = acc.passes();
  out.seconds = seconds(t0);
  out.visibilityPoints = runner.largestGroup;
  acc.fill(out);
  out.stats = imageStatistics(out.Y);
  return out;
}

}  // namespace lampyris
