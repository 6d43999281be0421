// The photon walk follows mirrors and smooth dielectrics in world space (scatterAtSurface),
// without their BSDF objects' local-frame sample. The second method is that sample itself: for
// random incidences on both sides, shading normals tilted off the geometric one, and dispersive
// indices, the world-space step gives the direction, weight and lobe of Mirror::sample and
// SmoothDielectric::sample in the interaction frame (with the flat-normal redo), to 1e-12.
#include <gtest/gtest.h>

#include <vector>

#include "lampyris/bsdf/models.h"
#include "lampyris/core/sampling.h"
#include "lampyris/trace/path/path_vertex.h"

namespace lampyris {

namespace {

struct Scattered {
  Vec3d wi;
  double weight;
  unsigned flags;
};

// The frame-based step as the walk took it before: sample in the interaction frame, redo on the
// flat normal when the lobe lands on the wrong side of the triangle.
std::optional<Scattered> inFrame(const SurfaceHit& hit, const Material& mat, const Vec3d& wo, double nm, double uLobe) {
  auto once = [&](const SurfaceHit& h) -> std::optional<Scattered> {
    bool flipped = false;
    const Frame f = interactionFrame(h, wo, !mat.isDielectric, &flipped);
    const auto s = mat.bsdf->sample(f.toLocal(wo), nm, uLobe, 0.5, 0.5, TransportMode::Importance);
    if (!s || !(s->weight > 0)) return std::nullopt;
    return Scattered{f.fromLocal(s->wi), s->weight, s->flags};
  };
  auto s = once(hit);
  if (s && ((dot(s->wi, hit.ng) * dot(wo, hit.ng) < 0) != ((s->flags & kTransmission) != 0))) {
    SurfaceHit flat = hit;
    flat.ns = hit.ng;
    s = once(flat);
  }
  return s;
}

}  // namespace

TEST(SpecularStep, WorldSpaceStepEqualsTheBsdfsOwnSampleInItsFrame) {
  Material mirror, glass;
  mirror.bsdf = makeMirror(Spectrum::constant(0.87));
  // PMMA by Cauchy (n = A + B/λ², B in µm²), tabulated as a scene's index would be.
  std::vector<double> tableNm, n;
  for (double l = 360; l <= 830; l += 10) {
    tableNm.push_back(l);
    n.push_back(1.4767 + 0.00435 / (l * l * 1e-6));
  }
  glass.bsdf = makeSmoothDielectric(Spectrum(tableNm, n, Spectrum::Outside::Clamp));
  glass.isDielectric = true;
  Rng draw(77, 0, 0);
  int compared = 0, transmitted = 0;
  for (int i = 0; i < 20000; ++i) {
    SurfaceHit hit;
    hit.ng = sampleUniformSphere(draw.uniform(), draw.uniform());
    hit.ns = normalize(hit.ng + sampleUniformSphere(draw.uniform(), draw.uniform()) * 0.2);
    const Vec3d wo = sampleUniformSphere(draw.uniform(), draw.uniform());
    const double nm = 400 + 300 * draw.uniform();
    for (const Material* m : {&mirror, &glass}) {
      Rng rng(5, 1, uint64_t(i)), copy = rng;
      const double uLobe = m->isDielectric ? copy.uniform() : 0.0;  // what the step will draw
      SurfaceScatter world;
      const bool scattered = scatterAtSurface(hit, *m, wo, nm, TransportMode::Importance, rng, world);
      const auto frame = inFrame(hit, *m, wo, nm, uLobe);
      ASSERT_EQ(scattered, frame.has_value()) << "case " << i;
      if (!scattered) continue;
      ++compared;
      transmitted += (world.flags & kTransmission) != 0;
      EXPECT_EQ(world.flags, frame->flags) << "case " << i;
      EXPECT_NEAR(world.weight, frame->weight, 1e-12) << "case " << i;
      EXPECT_LT(length(world.wi - frame->wi), 1e-12) << "case " << i;
    }
  }
  EXPECT_GT(compared, 30000);
  EXPECT_GT(transmitted, 5000);
}

}  // namespace lampyris
