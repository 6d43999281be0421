#include "lampyris/trace/camera_pass.h"

#include <cassert>
#include <cmath>
#include <numbers>

#include "lampyris/core/sampling.h"
#include "lampyris/trace/photon_walk.h"

namespace lampyris {

namespace {

constexpr double kPi = std::numbers::pi;

// Beer–Lambert absorption over a length, per spectral node.
void absorb(SpectralValues& T, const Medium& m, double lengthMm, const SpectralNodes& nodes) {
  if (!std::isfinite(lengthMm)) return;
  for (int k = 0; k < kSpectralNodes; ++k) T[size_t(k)] *= float(std::exp(-m.absorptionPerMm(nodes.nm(k)) * lengthMm));
}

// Per-node weight of a sampled lobe: non-delta lobes by eval/pdf; delta lobes by sampling
// again with the same numbers at each node (zero where the lobe changes; the direction is the
// geometry wavelength's: the camera path ignores dispersion's angular spread).
void lobeWeights(const Bsdf& bsdf, const Vec3d& woLocal, const BsdfSample& s, double uLobe, double u1, double u2,
                 const SpectralNodes& nodes, SpectralValues& w) {
  const bool delta = (s.flags & kSpecular) != 0;
  for (int k = 0; k < kSpectralNodes; ++k) {
    const double nm = nodes.nm(k);
    double v = 0;
    if (!delta) {
      v = bsdf.eval(woLocal, s.wi, nm, TransportMode::Radiance) * absCosTheta(s.wi) / s.pdf;
    } else {
      const auto sk = bsdf.sample(woLocal, nm, uLobe, u1, u2, TransportMode::Radiance);
      // Same lobe at this node: its weight counts even if dispersion turns the direction a
      // little (the path follows the geometry wavelength's direction). Zeroing the node
      // instead would drop the luminance of every dispersive lens (Cauchy PMMA halved it).
      if (sk && sk->flags == s.flags) v = sk->weight;
    }
    w[size_t(k)] = std::isfinite(v) ? float(v) : 0.0f;
  }
}

// Every direct-light deposit is checked in debug builds (assert): no NaN or Inf reaches a pixel.
void addDirect(XYZ& primary, const XYZ& c) {
  assert(isFinite(c) && "camera pass: a NaN or Inf reached a direct-light deposit");
  primary += c;
}

}  // namespace

double CameraTracer::insideFraction(const Vec3d& x, double radius, Rng& rng) const {
  // A randomly turned spherical Fibonacci set: the star-shaped part of the ball seen from x,
  // ∫ min(s(ω), R)³/3 dω over 4πR³/3, with s(ω) the distance to the first surface along ω.
  constexpr int kProbes = 16;
  const Frame turn = Frame::fromZ(sampleUniformSphere(rng.uniform(), rng.uniform()));
  const double spin = 2 * kPi * rng.uniform(), golden = kPi * (3 - std::sqrt(5.0));
  double sum = 0;
  for (int i = 0; i < kProbes; ++i) {
    const double z = 1 - (2 * i + 1) / double(kProbes), r = std::sqrt(1 - z * z), phi = spin + golden * i;
    const Vec3d d = turn.fromLocal({r * std::cos(phi), r * std::sin(phi), z});
    const RayHit h = embree_.intersect(Vec3f(x), Vec3f(d), float(radius));
    const double s = h.hit ? std::min(double(h.t), radius) / radius : 1.0;
    sum += s * s * s;
  }
  return sum / kProbes;
}

double CameraTracer::surfaceFraction(const SurfaceHit& hit, const Frame& f, double radius, Rng& rng) const {
  // Inside its own triangle (the common case on large flat faces) the disc is whole.
  const auto& tri = scene_.parts[hit.part].triangles[hit.triangle];
  const auto& verts = embree_.vertices(hit.part);
  double nearestEdge = INFINITY;
  for (int e = 0; e < 3; ++e) {
    const Vec3d a(verts[tri[size_t(e)]]), b(verts[tri[size_t((e + 1) % 3)]]);
    nearestEdge = std::min(nearestEdge, length(cross(b - a, hit.p - a)) / std::max(length(b - a), 1e-30));
  }
  if (nearestEdge >= radius) return 1.0;
  // A point of the disc is surface when looked for from above it finds a surface facing as this
  // one does, within the sphere (the photon gather's own test).
  auto onSurface = [&](double r, double phi) {
    const Vec3d above = hit.p + f.x * (r * std::cos(phi)) + f.y * (r * std::sin(phi)) + f.z * radius;
    const RayHit h = embree_.intersect(Vec3f(above), Vec3f(-f.z), float(2 * radius));
    if (!h.hit) return false;
    const SurfaceHit there = makeSurfaceHit(scene_, embree_, h);
    const Vec3d d = there.p - hit.p;
    return dot(there.ng, hit.ng) >= 0.5 && dot(d, d) < radius * radius;
  };
  const double spin = 2 * kPi * rng.uniform();
  // On a finely meshed face: six points near the rim, all surface, stand for the whole disc
  // (an edge slipping between two of them cuts off at most 3% of it).
  bool whole = true;
  for (int i = 0; i < 6 && whole; ++i) whole = onSurface(0.95 * radius, spin + kPi / 3 * i);
  if (whole) return 1.0;
  // At an edge: a randomly turned Vogel spiral of points over the disc.
  constexpr int kProbes = 16;
  const double golden = kPi * (3 - std::sqrt(5.0));
  int found = 0;
  for (int i = 0; i < kProbes; ++i) found += onSurface(radius * std::sqrt((i + 0.5) / kProbes), spin + golden * i);
  return std::max(found, 1) / double(kProbes);
}

double integrationRadius(double footprintMm, double cosTheta) {
  const double c = std::max(0.1, std::abs(cosTheta));
  return footprintMm / std::sqrt(kPi * c);
}

CameraTracer::CameraTracer(const Scene& scene, const EmbreeScene& embree, const ImageCamera& camera,
                           const SpectralNodes& nodes, const SourceLight& light, CameraSettings settings)
    : scene_(scene), embree_(embree), camera_(camera), nodes_(nodes), light_(light), settings_(settings) {
  if (settings_.backward) settings_.storePoints = false;
  settings_.depth = std::max(1, settings_.depth);
  settings_.samplesPerPixel = std::max(1, settings_.samplesPerPixel);
}

void CameraTracer::directAtSurface(const SurfaceHit& hit, const Frame& f, const Vec3d& woLocal, const Material& mat,
                                   const SpectralValues& T, double extinction, Rng& rng, XYZ& primary) const {
  const LightSample ls = light_.sample(hit.p, rng);
  if (!(ls.factor > 0)) return;
  const Vec3d wiLocal = f.toLocal(ls.wiWorld);
  const double fr = mat.bsdf->eval(woLocal, wiLocal, ls.nm, TransportMode::Radiance);
  if (!(fr > 0)) return;
  if (embree_.occluded(spawnOrigin(hit, ls.wiWorld), Vec3f(ls.wiWorld), float(ls.distanceMm * (1 - 1e-6)))) return;
  // An unoccluded source seen from inside a medium lies inside it too: attenuate by extinction.
  const double tr = extinction > 0 ? std::exp(-extinction * ls.distanceMm) : 1.0;
  addDirect(primary, cmf(ls.nm) * (ls.factor * fr * absCosTheta(wiLocal) * tr * nodes_.interpolate(T, ls.nm)));
}

void CameraTracer::directInMedium(const Vec3d& x, const Vec3d& toCamera, const Material& inside, const SpectralValues& T,
                                  Rng& rng, XYZ& primary) const {
  const LightSample ls = light_.sample(x, rng);
  if (!(ls.factor > 0)) return;
  if (embree_.occluded(Vec3f(x), Vec3f(ls.wiWorld), float(ls.distanceMm * (1 - 1e-6)))) return;
  const double extinction = inside.medium.absorptionPerMm(ls.nm) + inside.medium.scatteringPerMm;
  // Light travels along −wi and leaves toward the camera: the phase angle is between them.
  const double phase = henyeyGreenstein(dot(-ls.wiWorld, toCamera), inside.medium.g);
  addDirect(primary, cmf(ls.nm) * (ls.factor * phase * std::exp(-extinction * ls.distanceMm) * nodes_.interpolate(T, ls.nm)));
}

void CameraTracer::tracePath(uint32_t pixel, Rng& rng, std::vector<VisibilityPoint>& points, XYZ& primary) const {
  const CameraSettings& cs = settings_;
  const int W = camera_.width();
  const CameraRay ray = camera_.generate(double(pixel % uint32_t(W)) + rng.uniform(), double(pixel / uint32_t(W)) + rng.uniform());
  Vec3d o = ray.origin, dir = ray.dir;
  SpectralValues T;
  T.fill(float(1.0 / cs.samplesPerPixel));
  const double nmGeometry = nodes_.nm(std::min(kSpectralNodes - 1, int(rng.uniform() * kSpectralNodes)));
  MediumStack media;
  bool fromSurface = false;
  SurfaceHit last;
  double pathMm = 0;
  int nonDelta = 0, deltaSinceNonDelta = 0;
  auto diesCount = [&] { return nonDelta == 0 || (cs.backward && deltaSinceNonDelta > 0); };

  for (int bounce = 0; bounce < cs.maxBounces; ++bounce) {
    const Vec3f of = fromSurface ? spawnOrigin(last, dir) : Vec3f(o);
    const RayHit h = embree_.intersect(of, Vec3f(dir));
    if (bounce == 0) enterSolidLeftByFirstRay(scene_, embree_, h, dir, media);  // a camera inside a lens
    double segment = h.hit ? h.t : double(INFINITY);
    bool scattered = false;
    const Material* inside = media.empty() ? nullptr : scene_.materials[media.top()].get();
    if (inside) {
      if (inside->medium.scatters()) {
        const double flight = -std::log(1 - rng.uniform()) / inside->medium.scatteringPerMm;
        if (flight < segment) { segment = flight; scattered = true; }
      }
      absorb(T, inside->medium, segment, nodes_);
    }
    if (diesCount()) addDirect(primary, light_.emittedAlong(Vec3d(of), dir, segment, nodes_, T, rng));
    if (std::isfinite(segment)) pathMm += segment;

    if (scattered) {  // a volume vertex: always non-delta
      const Vec3d x = Vec3d(of) + dir * segment;
      directInMedium(x, -dir, *inside, T, rng, primary);
      const bool isLast = nonDelta + 1 >= cs.depth;
      if (cs.storePoints) {
        VisibilityPoint vp;
        vp.p = x;
        vp.wo = PackedUnitVector::pack(-dir);
        vp.radius = float(cs.radiusScale * integrationRadius(camera_.footprintMm(pathMm), 1.0));
        // Photon tracks fill only the part of the sphere inside the medium: near a surface the
        // estimate divides by that part's volume (folded into the throughput), not the sphere's.
        SpectralValues t = T;
        const double filled = insideFraction(x, vp.radius, rng);
        if (filled < 1)
          for (auto& v : t) v = float(double(v) / std::max(filled, 1e-3));
        vp.throughput = PackedSpectrum::pack(t);
        vp.pixel = pixel;
        vp.material = media.top();
        vp.volume = true;
        vp.last = isLast;
        points.push_back(vp);
        if (isLast) return;
      }
      const double cosT = sampleHenyeyGreensteinCos(inside->medium.g, rng.uniform());
      const double phi = 2 * kPi * rng.uniform();
      const double sinT = std::sqrt(std::max(0.0, 1 - cosT * cosT));
      // The camera path runs against the light: sample the reversed direction (HG is symmetric).
      dir = normalize(Frame::fromZ(dir).fromLocal({sinT * std::cos(phi), sinT * std::sin(phi), cosT}));
      o = x;
      fromSurface = false;
      ++nonDelta;
      deltaSinceNonDelta = 0;
      continue;
    }
    if (!h.hit) return;
    last = makeSurfaceHit(scene_, embree_, h);
    const Material& mat = *scene_.materials[last.material];
    if (mat.absorbs()) return;
    const Vec3d wo = -dir;
    bool flipped = false;
    Frame f = interactionFrame(last, wo, !mat.isDielectric, &flipped);
    Vec3d woLocal = f.toLocal(wo);
    bool isLast = false;
    if (!mat.bsdf->isSpecularOnly()) {
      const double extinction = inside ? inside->medium.scatteringPerMm + inside->medium.absorptionPerMm(nmGeometry) : 0.0;
      directAtSurface(last, f, woLocal, mat, T, extinction, rng, primary);
      isLast = nonDelta + 1 >= cs.depth;
      if (cs.storePoints) {
        VisibilityPoint vp;
        vp.p = last.p;
        vp.setFrame(f);
        vp.ng = PackedUnitVector::pack(last.ng);
        vp.wo = PackedUnitVector::pack(woLocal);
        vp.radius = float(cs.radiusScale * integrationRadius(camera_.footprintMm(pathMm), woLocal.z));
        // Photons land only on the part of the disc that is surface: at an edge the estimate
        // divides by that part's area (folded into the throughput), not the disc's.
        SpectralValues t = T;
        const double onSurface = surfaceFraction(last, f, vp.radius, rng);
        if (onSurface < 1)
          for (auto& v : t) v = float(double(v) / onSurface);
        vp.throughput = PackedSpectrum::pack(t);
        vp.pixel = pixel;
        vp.material = last.material;
        vp.last = isLast;
        points.push_back(vp);
      } else {
        isLast = false;
      }
    }
    const double uLobe = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
    auto s = mat.bsdf->sample(woLocal, nmGeometry, uLobe, u1, u2, TransportMode::Radiance);
    if (!s || !(s->weight > 0)) return;
    Vec3d wi = f.fromLocal(s->wi);
    const bool transmitted = (s->flags & kTransmission) != 0;
    if ((dot(wi, last.ng) * dot(wo, last.ng) < 0) != transmitted) {  // as the photon walk: redo on the flat normal
      SurfaceHit flat = last;
      flat.ns = last.ng;
      f = interactionFrame(flat, wo, !mat.isDielectric, &flipped);
      woLocal = f.toLocal(wo);
      s = mat.bsdf->sample(woLocal, nmGeometry, uLobe, u1, u2, TransportMode::Radiance);
      if (!s || !(s->weight > 0)) return;
      wi = f.fromLocal(s->wi);
    }
    const bool delta = (s->flags & kSpecular) != 0;
    if (isLast && !delta) return;  // the photons gathered at this point stand for the rest
    SpectralValues w;
    lobeWeights(*mat.bsdf, woLocal, *s, uLobe, u1, u2, nodes_, w);
    for (int k = 0; k < kSpectralNodes; ++k) T[size_t(k)] *= w[size_t(k)];
    if (delta) ++deltaSinceNonDelta;
    else { ++nonDelta; deltaSinceNonDelta = 0; }
    if (mat.isDielectric && transmitted) {
      if (dot(wo, last.ng) > 0) media.push(last.material);
      else media.pop(last.material);
    }
    // Russian roulette on the largest node, relative to the pixel's share.
    const double level = double(spectralMax(T)) * cs.samplesPerPixel;
    if (!(level > 0)) return;
    if (bounce >= 3 && level < 0.25) {
      if (rng.uniform() >= level / 0.25) return;
      for (auto& t : T) t = float(double(t) * 0.25 / level);
    }
    dir = normalize(wi);
    fromSurface = true;
  }
}

}  // namespace lampyris
