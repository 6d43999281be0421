// The camera pass weighs a smooth dielectric's sampled lobe at its 16 spectral nodes from a
// table of the index there (dielectricLobeWeights) instead of sampling the lobe again at each
// node (lobeWeightAt, which looks the index up and calls sampleSpecularInterface). The second
// method is lobeWeightAt itself: for random incidences from outside and inside, shading normals
// tilted off the geometric one, both transport modes, and incidences within a degree of the
// critical angle (where some nodes reflect totally and others refract with the same number),
// the table gives lobeWeightAt's weight at every node, to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "lampyris/bsdf/models.h"
#include "lampyris/core/sampling.h"
#include "lampyris/trace/path/path_vertex.h"

namespace lampyris {

namespace {

constexpr double kDegree = std::numbers::pi / 180;

// A unit direction at `theta` from n, about a random azimuth.
Vec3d atAngle(const Vec3d& n, double theta, Rng& draw) {
  const Frame f = Frame::fromZ(n);
  const double phi = 2 * std::numbers::pi * draw.uniform();
  return normalize(f.fromLocal({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)}));
}

}  // namespace

TEST(DielectricLobeWeights, TableOfIndicesGivesLobeWeightAtAtEveryNode) {
  // PMMA by Cauchy (n = A + B/λ², B in µm²), tabulated as a scene's index would be: its critical
  // angle moves from 41.7° at 400 nm to 42.3° at 700 nm.
  std::vector<double> tableNm, n;
  for (double l = 360; l <= 830; l += 10) {
    tableNm.push_back(l);
    n.push_back(1.4767 + 0.00435 / (l * l * 1e-6));
  }
  Material glass;
  glass.bsdf = makeSmoothDielectric(Spectrum(tableNm, n, Spectrum::Outside::Clamp));
  glass.isDielectric = true;
  const Spectrum& ior = *glass.bsdf->specularInterface()->spectrum;
  SpectralTable nodeNm{}, iorAtNodes{};
  for (int k = 0; k < kSpectralNodes; ++k) {
    nodeNm[size_t(k)] = 400 + 20 * k;
    iorAtNodes[size_t(k)] = ior(nodeNm[size_t(k)]);
  }
  Rng draw(31, 0, 0);
  int compared = 0, mixed = 0, refractedInRadiance = 0;
  for (int i = 0; i < 20000; ++i) {
    SurfaceHit hit;
    hit.ng = sampleUniformSphere(draw.uniform(), draw.uniform());
    hit.ns = i % 3 == 0 ? hit.ng : normalize(hit.ng + sampleUniformSphere(draw.uniform(), draw.uniform()) * 0.2);
    // Half the cases: from inside, within a degree of the critical angle about the shading normal.
    const bool nearCritical = i % 2 == 1;
    const Vec3d wo = nearCritical ? atAngle(-hit.ns, (41 + 2 * draw.uniform()) * kDegree, draw)
                                  : sampleUniformSphere(draw.uniform(), draw.uniform());
    const double nm = nodeNm[size_t(i % kSpectralNodes)];
    const TransportMode mode = i % 4 < 2 ? TransportMode::Radiance : TransportMode::Importance;
    Rng rng(9, 1, uint64_t(i));
    SurfaceScatter s;
    ScatterRecord how;
    if (!scatterAtSurface(hit, glass, wo, nm, mode, rng, s, &how)) continue;
    ASSERT_TRUE(how.specularInterface);
    const SpectralTable table = dielectricLobeWeights(s, how, iorAtNodes, mode);
    bool anyZero = false, anyLobe = false;
    for (int k = 0; k < kSpectralNodes; ++k) {
      const double expected = lobeWeightAt(s, how, glass, nodeNm[size_t(k)], mode);
      EXPECT_NEAR(table[size_t(k)], expected, 1e-12) << "case " << i << ", node " << k;
      anyZero = anyZero || expected == 0;
      anyLobe = anyLobe || expected > 0;
      refractedInRadiance += expected > 0 && expected < 1;
      ++compared;
    }
    mixed += anyZero && anyLobe;
  }
  EXPECT_GT(compared, 16 * 19000);
  EXPECT_GT(mixed, 100);                  // the lobe changes across the nodes in these cases: each node decided apart
  EXPECT_GT(refractedInRadiance, 10000);  // 1/η² weights compared, not only 0 and 1
}

}  // namespace lampyris
