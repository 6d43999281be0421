#include "lampyris/trace/camera_pass.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "lampyris/core/sampling.h"

namespace lampyris {

namespace {

constexpr double kPi = std::numbers::pi;
// A receiver's paths start this far off its plane along its normal, relative to the point's
// coordinates and the cell's size: past the float error of a surface the receiver lies on.
constexpr double kReceiverLift = 1e-5;

// Beer–Lambert absorption over a length, per spectral node.
void absorb(SpectralValues& T, const Medium& m, double lengthMm, const SpectralNodes& nodes) {
  if (!std::isfinite(lengthMm)) return;
  for (int k = 0; k < kSpectralNodes; ++k) T[size_t(k)] *= float(std::exp(-m.absorptionPerMm(nodes.nm(k)) * lengthMm));
}

// Every direct-light deposit is checked in debug builds (assert): no NaN or Inf reaches a pixel.
void addDirect(XYZ& primary, const XYZ& c) {
  assert(isFinite(c) && "camera pass: a NaN or Inf reached a direct-light deposit");
  primary += c;
}

}  // namespace

// A camera path: where it is, its throughput per spectral node, the media it is inside, and
// what it has counted so far (see the header's rules).
struct CameraTracer::Path {
  uint32_t pixel = 0;
  Vec3d o, dir;
  SpectralValues T{};
  double nmGeometry = 0;  // the wavelength its directions are sampled at
  MediumStack media;
  bool fromSurface = false;
  SurfaceHit last;
  double pathMm = 0;
  int nonDelta = 0, deltaSinceNonDelta = 0;
  double weight = 1;  // the pixel's share this sample carries (T starts at it)
  PathTracker visits{1};                // the parts touched, eye first (with path classes)
  CameraPathClasses* classes = nullptr;  // null: no path classes
  [[nodiscard]] bool diesCount(bool backward) const { return nonDelta == 0 || (backward && deltaSinceNonDelta > 0); }
};

Status CameraSettings::validate() const {
  if (depth < 1) return optionOutOfRange("backward_depth", depth, "≥ 1");
  if (!(radiusScale > 0) || !std::isfinite(radiusScale))
    return optionOutOfRange("radius_scale", radiusScale, "a finite number > 0");
  if (walk.maxBounces < 1) return optionOutOfRange("max_bounces", walk.maxBounces, "≥ 1");
  if (backward && storePoints)
    return Error{"", 0, 0,
                 "camera settings: found visibility points with plain backward tracing, expected one of them"};
  return {};
}

CameraTracer::CameraTracer(const Scene& scene, const EmbreeScene& embree, const ImageCamera& camera,
                           const SpectralNodes& nodes, const LightSampler& lights, CameraSettings settings)
    : scene_(scene), embree_(embree), camera_(camera), nodes_(nodes), lights_(lights), settings_(settings) {
  assert(settings_.validate().ok() && "camera pass: settings out of range (validate them first)");
}

void CameraTracer::deposit(const Path& path, XYZ& primary, const XYZ& c, VertexEvent at) const {
  addDirect(primary, c);
  if (!path.classes) return;
  const uint32_t W = uint32_t(camera_.width());
  const double pixels = double(W) * double(camera_.height());
  const PathClass key = joinPathClasses(PathClass{}, path.visits.current(), at, settings_.pathVisits);
  path.classes->tally[key].add(c.Y / pixels, double(path.pixel % W) + 0.5, double(path.pixel / W) + 0.5);
}

void CameraTracer::noteCameraSide(const Path& path) {
  if (path.classes) path.classes->points.push_back(path.visits.current());
}

void CameraTracer::directAtSurface(const Path& path, const Frame& f, const Vec3d& woLocal, const Material& mat,
                                   double extinction, PathSampler& rng, XYZ& primary) const {
  const SurfaceHit& hit = path.last;
  const LightSample ls = lights_.sampleLi(hit.p, rng);
  if (!(ls.weight > 0)) return;
  const Vec3d wiLocal = f.toLocal(ls.wiWorld);
  const double fr = mat.bsdf->eval(woLocal, wiLocal, ls.nm, TransportMode::Radiance);
  if (!(fr > 0)) return;
  if (embree_.occluded(spawnOrigin(hit, ls.wiWorld), Vec3f(ls.wiWorld), float(ls.distanceMm * (1 - 1e-6)))) return;
  // An unoccluded source seen from inside a medium lies inside it too: attenuate by extinction.
  const double tr = extinction > 0 ? std::exp(-extinction * ls.distanceMm) : 1.0;
  const bool sameSide = dot(ls.wiWorld, hit.ng) * dot(path.dir, hit.ng) < 0;  // the camera's ray arrives along −wo
  deposit(path, primary, cmf(ls.nm) * (ls.weight * fr * absCosTheta(wiLocal) * tr * nodes_.interpolate(path.T, ls.nm)),
          sameSide ? VertexEvent::Reflected : VertexEvent::Transmitted);
}

void CameraTracer::directInMedium(const Path& path, const Vec3d& x, const Material& inside, PathSampler& rng,
                                  XYZ& primary) const {
  const Vec3d toCamera = -path.dir;
  const LightSample ls = lights_.sampleLi(x, rng);
  if (!(ls.weight > 0)) return;
  if (embree_.occluded(Vec3f(x), Vec3f(ls.wiWorld), float(ls.distanceMm * (1 - 1e-6)))) return;
  const double extinction = inside.medium.absorptionPerMm(ls.nm) + inside.medium.scatteringPerMm;
  // Light travels along −wi and leaves toward the camera: the phase angle is between them.
  const double phase = henyeyGreensteinPdf(dot(-ls.wiWorld, toCamera), inside.medium.g);
  deposit(path, primary,
          cmf(ls.nm) * (ls.weight * phase * std::exp(-extinction * ls.distanceMm) * nodes_.interpolate(path.T, ls.nm)),
          VertexEvent::None);
}

void CameraTracer::tracePath(uint32_t pixel, double weight, PathSampler& rng, std::vector<VisibilityPoint>& points,
                             XYZ& primary, uint32_t tally, CameraPathClasses* classes) const {
  const uint32_t W = uint32_t(camera_.width());
  const double x = double(pixel % W) + rng.uniform(), y = double(pixel / W) + rng.uniform();
  const CameraRay ray = camera_.generate(x, y);
  Path path;
  path.pixel = tally == kTallyIsPixel ? pixel : tally;
  path.weight = weight;
  path.o = ray.origin;
  path.dir = ray.dir;
  path.T.fill(float(weight));
  path.nmGeometry = nodes_.nm(std::min(kSpectralNodes - 1, int(rng.uniform() * kSpectralNodes)));
  if (classes && settings_.pathVisits > 0) {
    path.classes = classes;
    path.visits = PathTracker(settings_.pathVisits);
  }
  if (camera_.receiver()) startOnReceiver(path, rng, primary);
  for (int bounce = 0; bounce < settings_.walk.maxBounces; ++bounce)
    if (!step(path, bounce, rng, points, primary)) return;
}

// E = ∫ L cos θ dω: with directions drawn by cos θ/π, each carries π·L. The shadow ray counts
// the light that arrives directly, on the receiver's normal side only.
void CameraTracer::startOnReceiver(Path& path, PathSampler& rng, XYZ& primary) const {
  Frame f;
  f.x = camera_.right();
  f.y = camera_.up();
  f.z = camera_.toObserver();
  const Vec3d& p = path.o;
  path.o = p + f.z * (kReceiverLift * (std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) + camera_.cellSideMm()));
  const LightSample ls = lights_.sampleLi(path.o, rng);
  const double cosTheta = dot(ls.wiWorld, f.z);
  if (ls.weight > 0 && cosTheta > 0 &&
      !embree_.occluded(Vec3f(path.o), Vec3f(ls.wiWorld), float(ls.distanceMm * (1 - 1e-6))))
    deposit(path, primary, cmf(ls.nm) * (path.weight * ls.weight * cosTheta), VertexEvent::None);
  const double u1 = rng.uniform(), u2 = rng.uniform();
  path.dir = normalize(f.fromLocal(sampleCosineHemisphere(u1, u2)));
  path.T.fill(float(kPi * path.weight));
  path.nonDelta = 1;
}

bool CameraTracer::lastPoint(const Path& path) const {
  return path.nonDelta + 1 >= settings_.depth + (camera_.receiver() ? 1 : 0);
}

bool CameraTracer::step(Path& path, int bounce, PathSampler& rng, std::vector<VisibilityPoint>& points,
                        XYZ& primary) const {
  const Vec3f of = path.fromSurface ? spawnOrigin(path.last, path.dir) : Vec3f(path.o);
  const RayHit h = embree_.intersect(of, Vec3f(path.dir));
  if (bounce == 0) enterSolidLeftByFirstRay(scene_, embree_, h, path.dir, path.media);  // a camera inside a lens
  double segment = h.hit ? h.t : double(INFINITY);
  bool scattered = false;
  const Material* inside = path.media.empty() ? nullptr : scene_.materials[path.media.top()].get();
  if (inside) {
    const Flight flight = flyThroughMedium(inside->medium, segment, rng);
    segment = flight.lengthMm;
    scattered = flight.scatters;
    absorb(path.T, inside->medium, segment, nodes_);
  }
  if (path.diesCount(settings_.backward))
    lights_.forEachEmission(Vec3d(of), path.dir, segment, rng, [&](const Emission& e) {
      deposit(path, primary, cmf(e.nm) * (e.weight * nodes_.interpolate(path.T, e.nm)), VertexEvent::None);
    });
  if (std::isfinite(segment)) path.pathMm += segment;
  if (scattered) return volumeVertex(path, Vec3d(of) + path.dir * segment, *inside, rng, points, primary);
  if (!h.hit) return false;
  path.last = makeSurfaceHit(scene_, embree_, h);
  return surfaceVertex(path, bounce, inside, rng, points, primary);
}

bool CameraTracer::volumeVertex(Path& path, const Vec3d& x, const Material& inside, PathSampler& rng,
                                std::vector<VisibilityPoint>& points, XYZ& primary) const {
  directInMedium(path, x, inside, rng, primary);
  const bool isLast = lastPoint(path);
  if (settings_.storePoints) {
    VisibilityPoint vp;
    vp.p = x;
    vp.wo = PackedUnitVector::pack(-path.dir);
    vp.radius = float(settings_.radiusScale * integrationRadius(camera_.footprintMm(path.pathMm), 1.0));
    // Photon tracks fill only the part of the sphere inside the medium: near a surface the
    // estimate divides by that part's volume (folded into the throughput), not the sphere's.
    SpectralValues t = path.T;
    const double filled = insideFraction(x, vp.radius, rng.rng());
    if (filled < 1)
      for (auto& v : t) v = float(double(v) / std::max(filled, 1e-3));
    vp.throughput = PackedSpectrum::pack(t);
    vp.pixel = path.pixel;
    vp.material = path.media.top();
    vp.volume = true;
    vp.last = isLast;
    points.push_back(vp);
    noteCameraSide(path);
    if (isLast) return false;
  }
  path.dir = scatterInMedium(path.dir, inside.medium.g, rng);
  path.o = x;
  path.fromSurface = false;
  ++path.nonDelta;
  path.deltaSinceNonDelta = 0;
  return true;
}

bool CameraTracer::nonSpecularVertex(const Path& path, const Material& mat, const Material* inside, PathSampler& rng,
                                     std::vector<VisibilityPoint>& points, XYZ& primary) const {
  const SurfaceHit& hit = path.last;
  const Vec3d wo = -path.dir;
  bool flipped = false;
  const Frame f = interactionFrame(hit, wo, !mat.isDielectric, &flipped);
  const Vec3d woLocal = f.toLocal(wo);
  const double extinction =
      inside ? inside->medium.scatteringPerMm + inside->medium.absorptionPerMm(path.nmGeometry) : 0.0;
  directAtSurface(path, f, woLocal, mat, extinction, rng, primary);
  if (!settings_.storePoints) return false;
  VisibilityPoint vp;
  vp.p = hit.p;
  vp.setFrame(f);
  vp.ng = PackedUnitVector::pack(hit.ng);
  vp.wo = PackedUnitVector::pack(woLocal);
  // A receiver's discs keep their area on slanted surfaces: its paths see whole hemispheres, no
  // pixel's footprint stretches there, and grazing discs would only gather more of one photon.
  const double cosSeen = camera_.receiver() ? 1.0 : woLocal.z;
  vp.radius = float(settings_.radiusScale * integrationRadius(camera_.footprintMm(path.pathMm), cosSeen));
  // Photons land only on the part of the disc that is surface: at an edge the estimate
  // divides by that part's area (folded into the throughput), not the disc's.
  SpectralValues t = path.T;
  const double onSurface = surfaceFraction(hit, f, vp.radius, rng.rng());
  if (onSurface < 1)
    for (auto& v : t) v = float(double(v) / onSurface);
  vp.throughput = PackedSpectrum::pack(t);
  vp.pixel = path.pixel;
  vp.material = hit.material;
  vp.last = lastPoint(path);
  points.push_back(vp);
  noteCameraSide(path);
  return vp.last;
}

bool CameraTracer::surfaceVertex(Path& path, int bounce, const Material* inside, PathSampler& rng,
                                 std::vector<VisibilityPoint>& points, XYZ& primary) const {
  const Material& mat = *scene_.materials[path.last.material];
  if (mat.absorbs()) return false;
  if (path.classes) path.visits.hit(path.last.part);
  const Vec3d wo = -path.dir;
  const bool isLast = !mat.bsdf->isSpecularOnly() && nonSpecularVertex(path, mat, inside, rng, points, primary);
  SurfaceScatter s;
  ScatterRecord how;
  if (!scatterAtSurface(path.last, mat, wo, path.nmGeometry, TransportMode::Radiance, rng, s, &how)) return false;
  const bool delta = (s.flags & kSpecular) != 0;
  if (isLast && !delta) return false;  // the photons gathered at this point stand for the rest
  if (path.classes) path.visits.scattered(s.flags);
  for (int k = 0; k < kSpectralNodes; ++k)
    path.T[size_t(k)] *= float(lobeWeightAt(s, how, mat, nodes_.nm(k), TransportMode::Radiance));
  if (delta) {
    ++path.deltaSinceNonDelta;
  } else {
    ++path.nonDelta;
    path.deltaSinceNonDelta = 0;
  }
  crossInterface(path.media, mat, path.last, wo, s.flags);
  // Russian roulette on the largest node, relative to the pixel's share.
  const double level = double(spectralMax(path.T)) / path.weight;
  if (!(level > 0)) return false;
  const double survive = rouletteFactor(settings_.walk, bounce, level, rng);
  if (survive == 0) return false;
  if (survive != 1)
    for (auto& t : path.T) t = float(double(t) * survive);
  path.dir = normalize(s.wi);
  path.fromSurface = true;
  return true;
}

}  // namespace lampyris
