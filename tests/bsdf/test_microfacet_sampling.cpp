// GGX visible-normal sampling (Heitz 2018) through the chi-square harness: the sampled normals
// follow ggxVisibleNormalPdf for rough and glossy α, at normal, oblique and grazing views and
// from below (the distribution is that of the flipped view).
#include <gtest/gtest.h>

#include "lampyris/bsdf/microfacet.h"
#include "lampyris/bsdf/testing.h"
#include "lampyris/core/statistics.h"

namespace lampyris {
namespace {

struct VndfCase {
  double alpha, thetaDeg;
  bool below;
};

const std::vector<VndfCase> kCases{
    {0.5, 0, false}, {0.5, 60, false}, {0.15, 30, false}, {0.15, 85, false}, {0.3, 45, true}};

// Family-wise significance 1 % over the cases (Šidák).
TEST(GgxVisibleNormals, FollowTheirPdf) {
  for (const VndfCase& c : kCases) {
    const Vec3d w = testing::incidentDirection(c.thetaDeg, c.below);
    testing::SamplerUnderTest s{"GGX VNDF",
                                testing::sphereDomain(),
                                [&](Rng& rng) -> std::optional<testing::ChiSquareDraw> {
                                  const double u1 = rng.uniform(), u2 = rng.uniform();
                                  const Vec3d h = sampleGgxVisibleNormal(w, c.alpha, u1, u2);
                                  return testing::ChiSquareDraw{h};
                                },
                                [&](const Vec3d& h) { return h.z > 0 ? ggxVisibleNormalPdf(w, h, c.alpha) : 0.0; },
                                {}};
    const auto r = testing::chiSquareTest(s);
    EXPECT_TRUE(r.passes(sidakThreshold(0.01, int(kCases.size()))))
        << "alpha " << c.alpha << " theta " << c.thetaDeg << ": " << r.toString();
    EXPECT_NEAR(r.integratedPdf, 1, 1e-3) << "alpha " << c.alpha << " theta " << c.thetaDeg;
  }
}

}  // namespace
}  // namespace lampyris
