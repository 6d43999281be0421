#include "lampyris/trace/path/path_vertex.h"

#include <cmath>

#include "lampyris/bsdf/fresnel.h"
#include "lampyris/core/sampling.h"

namespace lampyris {

namespace {

// The interaction normal: shading, unless it disagrees with the geometric normal about wo's
// side (or the BSDF would see the wrong side).
Vec3d interactionNormal(const SurfaceHit& hit, const Vec3d& wo) {
  return dot(wo, hit.ns) * dot(wo, hit.ng) <= 0 ? hit.ng : hit.ns;
}

bool onTheRightSide(const SurfaceScatter& s, const Vec3d& wo, const Vec3d& ng) {
  return (dot(s.wi, ng) * dot(wo, ng) < 0) == ((s.flags & kTransmission) != 0);
}

bool followSpecular(const SpecularInterface& si, const Vec3d& wo, const Vec3d& n, double nm, double uLobe,
                    TransportMode mode, SurfaceScatter& out) {
  const auto b = sampleSpecularInterface(si, wo, n, nm, uLobe, mode);
  if (!b) return false;
  out = {b->wi, b->weight, b->flags};
  return true;
}

// Any BSDF, sampled in the interaction frame about hit's normals with the numbers u.
template <bool kRecord>
bool sampleInFrame(const SurfaceHit& hit, const Material& mat, const Vec3d& wo, double nm, TransportMode mode,
                   const double u[3], SurfaceScatter& out, ScatterRecord* record) {
  bool flipped = false;
  const Frame f = interactionFrame(hit, wo, !mat.isDielectric, &flipped);
  const Vec3d woLocal = f.toLocal(wo);
  const auto s = mat.bsdf->sample(woLocal, nm, u[0], u[1], u[2], mode);
  if (!s) return false;
  out = {f.fromLocal(s->wi), s->weight, s->flags};
  if constexpr (kRecord) {
    record->frame = f;
    record->woLocal = woLocal;
    record->wiLocal = s->wi;
    record->pdf = s->pdf;
  }
  return true;
}

}  // namespace

void enterSolidLeftByFirstRay(const Scene& scene, const EmbreeScene& embree, const RayHit& h, const Vec3d& dir,
                              MediumStack& media) {
  if (!h.hit || !media.empty()) return;
  const TriangleRecord& first = embree.triangle(h.part, h.triangle);
  if (scene.materials[first.material]->isDielectric && dot(dir, first.ng) > 0) media.push(first.material);
}

namespace {

// The scatter, with the record filled in or not (the photon walk needs none: no cost for it).
template <bool kRecord, typename Random>
bool scatter(const SurfaceHit& hit, const Material& mat, const Vec3d& wo, double nm, TransportMode mode, Random& rng,
             SurfaceScatter& out, ScatterRecord* record) {
  if (const auto si = mat.bsdf->specularInterface()) {
    const double uLobe = si->kind == SpecularInterface::Kind::Dielectric ? rng.uniform() : 0.0;
    Vec3d n = interactionNormal(hit, wo);
    bool ok = followSpecular(*si, wo, n, nm, uLobe, mode, out);
    if (ok && out.weight > 0 && !onTheRightSide(out, wo, hit.ng)) {
      n = hit.ng;
      ok = followSpecular(*si, wo, n, nm, uLobe, mode, out);
    }
    if constexpr (kRecord) {
      record->specularInterface = true;
      record->wo = wo;
      record->n = n;
      record->uLobe = uLobe;
    }
    return ok && out.weight > 0;
  }
  const double u[3] = {rng.uniform(), rng.uniform(), rng.uniform()};
  bool ok = sampleInFrame<kRecord>(hit, mat, wo, nm, mode, u, out, record);
  if (ok && out.weight > 0 && !onTheRightSide(out, wo, hit.ng)) {
    SurfaceHit flat = hit;
    flat.ns = hit.ng;
    ok = sampleInFrame<kRecord>(flat, mat, wo, nm, mode, u, out, record);
  }
  if constexpr (kRecord) {
    record->specularInterface = false;
    record->uLobe = u[0];
    record->u1 = u[1];
    record->u2 = u[2];
  }
  return ok && out.weight > 0;
}

}  // namespace

template <typename Random>
bool scatterAtSurface(const SurfaceHit& hit, const Material& mat, const Vec3d& wo, double nm, TransportMode mode,
                      Random& rng, SurfaceScatter& out, ScatterRecord* record) {
  return record ? scatter<true>(hit, mat, wo, nm, mode, rng, out, record)
                : scatter<false>(hit, mat, wo, nm, mode, rng, out, nullptr);
}
template bool scatterAtSurface(const SurfaceHit&, const Material&, const Vec3d&, double, TransportMode, Rng&,
                               SurfaceScatter&, ScatterRecord*);
template bool scatterAtSurface(const SurfaceHit&, const Material&, const Vec3d&, double, TransportMode, PathSampler&,
                               SurfaceScatter&, ScatterRecord*);

double lobeWeightAt(const SurfaceScatter& s, const ScatterRecord& how, const Material& mat, double nm,
                    TransportMode mode) {
  double v = 0;
  if (!(s.flags & kSpecular)) {
    v = mat.bsdf->eval(how.woLocal, how.wiLocal, nm, mode) * absCosTheta(how.wiLocal) / how.pdf;
  } else if (how.specularInterface) {
    const auto b = sampleSpecularInterface(*mat.bsdf->specularInterface(), how.wo, how.n, nm, how.uLobe, mode);
    if (b && b->flags == s.flags) v = b->weight;
  } else {
    const auto b = mat.bsdf->sample(how.woLocal, nm, how.uLobe, how.u1, how.u2, mode);
    // Same lobe at this wavelength: its weight counts even if dispersion turns the direction a
    // little (the path follows the sampled wavelength's direction); zeroing it instead would
    // drop the light of every dispersive lens.
    if (b && b->flags == s.flags) v = b->weight;
  }
  return std::isfinite(v) ? v : 0.0;
}

SpectralTable dielectricLobeWeights(const SurfaceScatter& s, const ScatterRecord& how, const SpectralTable& iorAtNodes,
                                    TransportMode mode) {
  SpectralTable w{};
  const double c = dot(how.wo, how.n);
  if (c == 0) return w;  // as sampleSpecularInterface: no lobe for wo in the surface
  const bool reflected = (s.flags & kReflection) != 0;
  for (int k = 0; k < kSpectralNodes; ++k) {
    const DielectricFresnel d = dielectricFresnel(c, iorAtNodes[size_t(k)]);
    const bool reflects = d.totalInternalReflection || how.uLobe < d.F;
    const double v = reflects || mode != TransportMode::Radiance ? 1.0 : d.radianceScale();
    w[size_t(k)] = reflects == reflected && std::isfinite(v) ? v : 0.0;
  }
  return w;
}

namespace {
// A fixed lobe number: 0 always reflects (uLobe < F), just below 1 refracts unless F is 1.
struct FixedLobe {
  double u;
  double uniform() const { return u; }
};
}  // namespace

bool splitDielectric(const SurfaceHit& hit, const Material& mat, const Vec3d& wo, double nm,
                     const SpectralTable& iorAtNodes, TransportMode mode, SplitLobes& out) {
  const SpecularInterface* si = mat.bsdf->specularInterface();
  if (!si || si->kind != SpecularInterface::Kind::Dielectric) return false;
  FixedLobe reflect{0.0}, refract{std::nextafter(1.0, 0.0)};
  ScatterRecord how;
  if (!scatter<true>(hit, mat, wo, nm, mode, reflect, out.reflected, &how) ||
      !scatter<false>(hit, mat, wo, nm, mode, refract, out.refracted, nullptr) ||
      !(out.reflected.flags & kReflection) || !(out.refracted.flags & kTransmission))
    return false;
  out.n = how.n;
  const double c = dot(wo, how.n);
  for (int k = 0; k < kSpectralNodes; ++k) {
    const DielectricFresnel d = dielectricFresnel(c, iorAtNodes[size_t(k)]);
    out.reflectedShare[size_t(k)] = float(d.F);
    out.refractedShare[size_t(k)] = float((1 - d.F) * (mode == TransportMode::Radiance ? d.radianceScale() : 1.0));
  }
  return true;
}

Frame interactionFrame(const SurfaceHit& hit, const Vec3d& wo, bool twoSided, bool* flipped) {
  Vec3d n = interactionNormal(hit, wo);
  *flipped = false;
  if (twoSided && dot(wo, n) < 0) {  // surfaces reflect on both sides: face wo
    n = -n;
    *flipped = true;
  }
  return Frame::fromZ(n);
}

}  // namespace lampyris
