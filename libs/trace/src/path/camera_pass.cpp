#include "lampyris/trace/path/camera_pass.h"

#include <algorithm>
#include <array>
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
// Dielectric lobes are split (both followed) before a path's first non-delta vertex while the
// smaller branch carries at least this share of the sample (reflections of a few per cent: the
// ghost images of the dies), and at most kMaxBranches are pending.
constexpr double kSplitAbove = 0.01;
constexpr int kMaxBranches = 8;
// The footprint by ray differentials stays within this factor of the path-length one.
constexpr double kDifferentialRange = 8;

// Beer–Lambert absorption over a length, per spectral node, from the medium's absorption
// coefficients there (1/mm).
void absorb(SpectralValues& T, const SpectralTable& absorptionPerMm, double lengthMm) {
  if (!std::isfinite(lengthMm)) return;
  for (int k = 0; k < kSpectralNodes; ++k) T[size_t(k)] *= float(std::exp(-absorptionPerMm[size_t(k)] * lengthMm));
}

// Every direct-light deposit is checked in debug builds (assert): no NaN or Inf reaches a pixel.
void addDirect(XYZ& primary, const XYZ& c) {
  assert(isFinite(c) && "camera pass: a NaN or Inf reached a direct-light deposit");
  primary += c;
}

// The integration radius at a surface point: the disc of the pixel's footprint there, by the ray
// differentials while the path has come through specular bounces only, else (or when they
// failed) by the path length (integrationRadius).
double footprintRadius(const ImageCamera& camera, const RayDifferential& rd, bool viaSpecularOnly, double pathMm,
                       double cosSeen) {
  const double byLength = integrationRadius(camera.footprintMm(pathMm), cosSeen);
  if (!rd.valid || !viaSpecularOnly) return byLength;
  const double r = std::sqrt(rd.footprintAreaMm2() / kPi);
  return r > 0 && std::isfinite(r) ? std::clamp(r, byLength / kDifferentialRange, byLength * kDifferentialRange)
                                   : byLength;
}

// eta = n_transmitted / n_incident of a refraction from wo about n (outward, as the bounce's).
double refractionEta(const Material& mat, const Vec3d& wo, const Vec3d& n, double nm) {
  const SpecularInterface* si = mat.bsdf->specularInterface();
  const double ior = si ? (*si->spectrum)(nm) : 1.0;
  return dot(wo, n) > 0 ? ior : 1 / ior;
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
  RayDifferential rd;  // the pixel's footprint, while only specular bounces came before
  int nonDelta = 0, deltaSinceNonDelta = 0;
  double weight = 1;        // the pixel's share this sample carries (T starts at it)
  double rouletteBase = 1;  // the throughput roulette measures losses from: weight × the split shares taken
  int bounce = 0;
  PathTracker visits{1};                 // the parts touched, eye first (with path classes)
  CameraPathClasses* classes = nullptr;  // null: no path classes
  [[nodiscard]] bool diesCount(bool backward) const { return nonDelta == 0 || (backward && deltaSinceNonDelta > 0); }
};

// The branches split off a path (splitAtDielectric), traced after it, last split first.
struct CameraTracer::Branches {
  std::array<Path, kMaxBranches> paths;
  int size = 0;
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
  specularAtNodes_.resize(scene.materials.size());
  absorptionAtNodes_.resize(scene.materials.size());
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    const Material& mat = *scene.materials[m];
    const Bsdf* bsdf = mat.bsdf.get();  // null: an absorber
    if (const SpecularInterface* si = bsdf ? bsdf->specularInterface() : nullptr)
      specularAtNodes_[m] = nodes.tabulate([&](double nm) { return (*si->spectrum)(nm); });
    absorptionAtNodes_[m] = nodes.tabulate([&](double nm) { return mat.medium.absorptionPerMm(nm); });
  }
}

void CameraTracer::deposit(const Path& path, XYZ& primary, const XYZ& c, VertexEvent at) const {
  addDirect(primary, c);
  if (!path.classes) return;
  const PathClass key = joinPathClasses(PathClass{}, path.visits.current(), at, settings_.pathVisits);
  addToImageClass(path.classes->tally, key, c.Y, path.pixel, uint32_t(camera_.width()),
                  double(camera_.width()) * double(camera_.height()));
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
  path.rouletteBase = weight;
  path.o = ray.origin;
  path.dir = ray.dir;
  path.rd = cameraDifferentials(camera_, ray);
  path.T.fill(float(weight));
  path.nmGeometry = nodes_.nm(std::min(kSpectralNodes - 1, int(rng.uniform() * kSpectralNodes)));
  if (classes && settings_.pathVisits > 0) {
    path.classes = classes;
    path.visits = PathTracker(settings_.pathVisits);
  }
  if (camera_.receiver()) startOnReceiver(path, rng, primary);
  Branches pending;
  for (;;) {
    while (path.bounce < settings_.walk.maxBounces && step(path, rng, points, primary, pending)) ++path.bounce;
    if (pending.size == 0) return;
    path = pending.paths[size_t(--pending.size)];
  }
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

bool CameraTracer::step(Path& path, PathSampler& rng, std::vector<VisibilityPoint>& points, XYZ& primary,
                        Branches& pending) const {
  const int bounce = path.bounce;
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
    absorb(path.T, absorptionAtNodes_[path.media.top()], segment);
  }
  if (path.diesCount(settings_.backward))
    lights_.forEachEmission(Vec3d(of), path.dir, segment, rng, [&](const Emission& e) {
      deposit(path, primary, cmf(e.nm) * (e.weight * nodes_.interpolate(path.T, e.nm)), VertexEvent::None);
    });
  if (std::isfinite(segment)) path.pathMm += segment;
  if (scattered) path.rd.valid = false;
  if (scattered) return volumeVertex(path, Vec3d(of) + path.dir * segment, *inside, rng, points, primary);
  if (!h.hit) return false;
  path.last = makeSurfaceHit(scene_, embree_, h);
  path.rd.transfer(path.dir, h.t, path.last.ng);
  return surfaceVertex(path, inside, rng, points, primary, pending);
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
  vp.radius =
      float(settings_.radiusScale * footprintRadius(camera_, path.rd, path.nonDelta == 0, path.pathMm, cosSeen));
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

// Both lobes of a dielectric followed, each with its share (SplitLobes), the reflection as a
// pending branch: no roulette here, each branch's later losses count from its share.
bool CameraTracer::splitAtDielectric(Path& path, const Material& mat, Branches& pending) const {
  if (path.nonDelta > 0 || pending.size == kMaxBranches || !mat.isDielectric) return false;
  SplitLobes lobes;
  const Vec3d wo = -path.dir;
  if (!splitDielectric(path.last, mat, wo, path.nmGeometry, specularAtNodes_[path.last.material],
                       TransportMode::Radiance, lobes))
    return false;
  const double level = double(spectralMax(path.T)) / path.weight;
  if (level * std::min(double(spectralMax(lobes.reflectedShare)), double(spectralMax(lobes.refractedShare))) <
      kSplitAbove)
    return false;
  auto follow = [&](Path& p, const SurfaceScatter& s, const SpectralValues& share) {
    for (int k = 0; k < kSpectralNodes; ++k) p.T[size_t(k)] *= share[size_t(k)];
    p.rouletteBase *= double(spectralMax(share));
    if (p.classes) p.visits.scattered(s.flags);
    ++p.deltaSinceNonDelta;
    crossInterface(p.media, mat, p.last, wo, s.flags);
    p.dir = normalize(s.wi);
    const bool refracted = (s.flags & kTransmission) != 0;
    p.rd.bounce(p.last, embree_.triangle(p.last.part, p.last.triangle), lobes.n, wo, p.dir, refracted,
                refracted ? refractionEta(mat, wo, lobes.n, p.nmGeometry) : 1.0);
    p.fromSurface = true;
  };
  Path& branch = pending.paths[size_t(pending.size++)];
  branch = path;
  follow(branch, lobes.reflected, lobes.reflectedShare);
  ++branch.bounce;
  follow(path, lobes.refracted, lobes.refractedShare);
  return true;
}

// The sampled lobe's weight at each node: a mirror's reflectance, a smooth dielectric's lobe
// from the index at the nodes (`specular`), any other lobe by lobeWeightAt.
void CameraTracer::scaleByLobeWeights(SpectralValues& T, const SurfaceScatter& s, const ScatterRecord& how,
                                      const Material& mat, const SpectralTable& specular) const {
  const SpecularInterface* si = how.specularInterface ? mat.bsdf->specularInterface() : nullptr;
  if (si && si->kind == SpecularInterface::Kind::Mirror) {
    for (int k = 0; k < kSpectralNodes; ++k) T[size_t(k)] *= float(specular[size_t(k)]);
  } else if (si) {
    const SpectralTable w = dielectricLobeWeights(s, how, specular, TransportMode::Radiance);
    for (int k = 0; k < kSpectralNodes; ++k) T[size_t(k)] *= float(w[size_t(k)]);
  } else {
    for (int k = 0; k < kSpectralNodes; ++k)
      T[size_t(k)] *= float(lobeWeightAt(s, how, mat, nodes_.nm(k), TransportMode::Radiance));
  }
}

bool CameraTracer::surfaceVertex(Path& path, const Material* inside, PathSampler& rng,
                                 std::vector<VisibilityPoint>& points, XYZ& primary, Branches& pending) const {
  const Material& mat = *scene_.materials[path.last.material];
  if (mat.absorbs()) return false;
  if (path.classes) path.visits.hit(path.last.part);
  const int bounce = path.bounce;
  const Vec3d wo = -path.dir;
  if (mat.bsdf->isSpecularOnly() && splitAtDielectric(path, mat, pending)) return true;
  const bool isLast = !mat.bsdf->isSpecularOnly() && nonSpecularVertex(path, mat, inside, rng, points, primary);
  SurfaceScatter s;
  ScatterRecord how;
  if (!scatterAtSurface(path.last, mat, wo, path.nmGeometry, TransportMode::Radiance, rng, s, &how)) return false;
  const bool delta = (s.flags & kSpecular) != 0;
  if (isLast && !delta) return false;  // the photons gathered at this point stand for the rest
  if (path.classes) path.visits.scattered(s.flags);
  scaleByLobeWeights(path.T, s, how, mat, specularAtNodes_[path.last.material]);
  const bool refracted = (s.flags & kTransmission) != 0;
  if (delta && how.specularInterface)
    path.rd.bounce(path.last, embree_.triangle(path.last.part, path.last.triangle), how.n, wo, normalize(s.wi),
                   refracted, refracted ? refractionEta(mat, wo, how.n, path.nmGeometry) : 1.0);
  else
    path.rd.valid = false;
  if (delta) {
    ++path.deltaSinceNonDelta;
  } else {
    ++path.nonDelta;
    path.deltaSinceNonDelta = 0;
  }
  crossInterface(path.media, mat, path.last, wo, s.flags);
  // Russian roulette on the largest node, relative to the pixel's share.
  const double level = double(spectralMax(path.T)) / path.rouletteBase;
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
