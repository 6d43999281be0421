#include "lampyris/trace/photon_walk.h"

#include <numbers>

namespace lampyris {

double sampleHenyeyGreensteinCos(double g, double u) {
  if (std::abs(g) < 1e-4) return 1 - 2 * u;
  const double s = (1 - g * g) / (1 - g + 2 * g * u);
  return std::clamp((1 + g * g - s * s) / (2 * g), -1.0, 1.0);
}

double henyeyGreenstein(double cosTheta, double g) {
  const double d = 1 + g * g - 2 * g * cosTheta;
  return (1 - g * g) / (4 * std::numbers::pi * d * std::sqrt(d));
}

namespace {

// The interaction normal: shading, unless it disagrees with the geometric normal about wo's
// side (or the BSDF would see the wrong side).
Vec3d interactionNormal(const SurfaceHit& hit, const Vec3d& wo) {
  return dot(wo, hit.ns) * dot(wo, hit.ng) <= 0 ? hit.ng : hit.ns;
}

// Any BSDF, sampled in the interaction frame about hit's normals.
std::optional<Scattered> sampleInFrame(const SurfaceHit& hit, const Material& mat, const Vec3d& wo, double nm, double uLobe,
                                       double u1, double u2) {
  bool flipped = false;
  const Frame f = interactionFrame(hit, wo, !mat.isDielectric, &flipped);
  const auto s = mat.bsdf->sample(f.toLocal(wo), nm, uLobe, u1, u2, TransportMode::Importance);
  if (!s) return std::nullopt;
  return Scattered{f.fromLocal(s->wi), s->weight, s->flags};
}

bool onTheRightSide(const Scattered& s, const Vec3d& wo, const Vec3d& ng) {
  return (dot(s.wi, ng) * dot(wo, ng) < 0) == ((s.flags & kTransmission) != 0);
}

}  // namespace

std::optional<Scattered> scatterAtSurface(const SurfaceHit& hit, const Material& mat, const Vec3d& wo, double nm, Rng& rng) {
  if (const auto si = mat.bsdf->specularInterface()) {
    const double uLobe = si->kind == SpecularInterface::Kind::Dielectric ? rng.uniform() : 0.0;
    auto follow = [&](const Vec3d& n) -> std::optional<Scattered> {
      const auto b = sampleSpecularInterface(*si, wo, n, nm, uLobe, TransportMode::Importance);
      if (!b) return std::nullopt;
      return Scattered{b->wi, b->weight, b->flags};
    };
    auto s = follow(interactionNormal(hit, wo));
    if (s && s->weight > 0 && !onTheRightSide(*s, wo, hit.ng)) s = follow(hit.ng);
    if (!s || !(s->weight > 0)) return std::nullopt;
    return s;
  }
  const double uLobe = rng.uniform(), u1 = rng.uniform(), u2 = rng.uniform();
  auto s = sampleInFrame(hit, mat, wo, nm, uLobe, u1, u2);
  if (s && s->weight > 0 && !onTheRightSide(*s, wo, hit.ng)) {
    SurfaceHit flat = hit;
    flat.ns = hit.ng;
    s = sampleInFrame(flat, mat, wo, nm, uLobe, u1, u2);
  }
  if (!s || !(s->weight > 0)) return std::nullopt;
  return s;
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
