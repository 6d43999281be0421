#include "lampyris/trace/images/image_plan.h"

#include <algorithm>

#include "lampyris/core/sobol.h"

#include "images/camera_blocks.h"
#include "lampyris/trace/path/camera_pass.h"
#include "lampyris/trace/path/rng_streams.h"

namespace lampyris {

namespace {

constexpr long kReceiverPathsPerCell[2] = {16, 1024};  // the plan's range

bool anyScatteringMedium(const Scene& scene) {
  for (const auto& m : scene.materials)
    if (m->medium.scatters()) return true;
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
      const Vec3d n = normalize(
          cross(part.positions[tri[1]] - part.positions[tri[0]], part.positions[tri[2]] - part.positions[tri[0]]));
      if (length(n0) == 0)
        n0 = n;
      else if (dot(n, n0) < 1 - 1e-9)
        flat = false;
    }
    lit += any;
  }
  return lit > 1 || (lit == 1 && !flat) || anyScatteringMedium(scene);
}

// Does the camera store visibility points (see a surface that is not purely specular)? A grid
// of at most 64 × 64 pixels, row blocks at a time, until a block has found some.
long probeVisibilityPoints(const Scene& scene, const EmbreeScene& embree, const ImageCamera& camera) {
  LightSampler lights(scene);
  SpectralNodes nodes(scene);
  CameraSettings cs;
  cs.depth = std::max(1, scene.trace.backwardDepth);
  cs.walk.maxBounces = std::max(1, std::min(scene.trace.maxBounces, 64));
  CameraTracer tracer(scene, embree, camera, nodes, lights, cs);
  const int step = std::max(1, std::max(camera.width(), camera.height()) / 64);
  auto traceRow = [&](int i, std::vector<VisibilityPoint>& points) {
    const int y = i * step;
    for (int x = 0; x < camera.width(); x += step) {
      Rng rng(scene.trace.seed, kProbeStream, uint64_t(y) * uint64_t(camera.width()) + uint64_t(x));
      PathSampler sampler(0, mixBits(scene.trace.seed, uint64_t(y), uint64_t(x)), rng);
      XYZ ignored;
      tracer.tracePath(uint32_t(y * camera.width() + x), 1.0, sampler, points, ignored);
    }
  };
  long seen = 0;
  auto count = [&](std::vector<VisibilityPoint>& points) {
    seen += long(points.size());
    return seen == 0;
  };
  traceRowBlocks<std::vector<VisibilityPoint>>((camera.height() + step - 1) / step, traceRow, count);
  return seen;
}

}  // namespace

std::string toString(ImageMethod m) {
  switch (m) {
    case ImageMethod::Auto:
      return "auto";
    case ImageMethod::Bidirectional:
      return "bidirectional";
    case ImageMethod::BackwardOnly:
      return "backward";
    case ImageMethod::ForwardOnly:
      return "forward";
  }
  return "unknown";
}

Result<ImageMethod> imageMethodFromString(const std::string& s) {
  for (ImageMethod m :
       {ImageMethod::Auto, ImageMethod::Bidirectional, ImageMethod::BackwardOnly, ImageMethod::ForwardOnly})
    if (toString(m) == s) return m;
  return Error{"", 0, 0, "found image method '" + s + "', expected auto, bidirectional, backward or forward"};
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
        p.notes.push_back(who +
                          "the camera sees only specular surfaces: plain backward tracing to the dies, no photon pass");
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
    p.notes.push_back(
        who + (p.media && p.photonPass ? "volume visibility points in scattering media" : "no volume estimate"));
  return p;
}

ImagePlan planReceiver(const Scene& scene, const IlluminanceReceiver& receiver, int requestedSamples,
                       long photonsPerPass) {
  ImagePlan p;
  p.media = anyScatteringMedium(scene);
  bool scatters = p.media;
  for (const auto& part : scene.parts)
    for (uint32_t m : part.triangleMaterial) scatters = scatters || !scene.materials[m]->absorbs();
  const std::string who = "receiver '" + receiver.name + "': ";
  if (scatters) {
    p.method = ImageMethod::Bidirectional;
    p.photonPass = true;
    p.notes.push_back(who +
                      "bidirectional: paths from its cells (direct light by shadow rays), photons gathered "
                      "where they first meet a diffuse surface or a medium, photons through specular surfaces "
                      "only binned");
  } else {
    p.method = ImageMethod::BackwardOnly;
    p.notes.push_back(who +
                      "bidirectional, lit only directly (nothing scatters light): shadow rays alone, no "
                      "photon pass");
  }
  // A receiver has few cells beside an image's pixels, and each of its paths sees a whole
  // hemisphere: many paths per cell, stratified, cost about what the photons do (a camera path
  // traces about as many rays as a photon) and take most of the noise away.
  const long cells = long(receiver.cellsU) * long(receiver.cellsV);
  const long balanced = std::clamp(photonsPerPass / cells, kReceiverPathsPerCell[0], kReceiverPathsPerCell[1]);
  p.samplesPerPixel = requestedSamples >= 1 ? requestedSamples : int(balanced);
  p.notes.push_back(who + std::to_string(p.samplesPerPixel) +
                    " stratified paths per cell and pass (Owen-scrambled Sobol" +
                    (requestedSamples >= 1 ? ", samples_per_pixel)" : ", the plan's choice)"));
  return p;
}

void choosePixelSamples(ImagePlan& plan, int requested, const std::string& imageName) {
  // A pass's camera paths should cost about what its photons do, and edges (die images seen
  // through the optics) need many stratified samples: 16 per pixel where the camera pass is
  // the whole method, 8 beside a photon pass, 1 for forward binning (no camera paths).
  const int chosen = plan.method == ImageMethod::ForwardOnly ? 1 : plan.photonPass ? 8 : 16;
  plan.samplesPerPixel = requested >= 1 ? requested : chosen;
  if (plan.method == ImageMethod::ForwardOnly) return;
  plan.notes.push_back("image '" + imageName + "': " + std::to_string(plan.samplesPerPixel) +
                       " stratified camera samples per pixel and pass (Owen-scrambled Sobol" +
                       (requested >= 1 ? ", samples_per_pixel)" : ", the plan's choice)"));
}

}  // namespace lampyris
