// The paraboloid reflector of the far-field study (tests/bench/paraboloid_study): its STEP imports with
// the reflection-law normals everywhere, the apex included; and the part JSON / info short form.
#include <cstdlib>

#include "cad_test_util.h"
#include "lampyris/cad/step_writer.h"

namespace lampyris::cad {
namespace {

TEST(ParaboloidReflector, NormalsFollowTheReflectionLawUpToTheApex) {
  const std::string path = testing::scratchDir("paraboloid") + "/paraboloid.step";
  const double focal = 10, aperture = 30;
  ASSERT_TRUE(writeParaboloidReflectorStep(path, focal, aperture).ok());
  auto model = importStep(path, testing::uncached(0.01, 5));
  ASSERT_TRUE(model.ok()) << model.error().toString();
  ASSERT_EQ(model->parts.size(), 1u);
  const Part& p = model->parts[0];
  EXPECT_EQ(p.name, "Paraboloid");
  const Vec3d focus{0, -focal, 0}, axis{0, -1, 0};
  double worst = 0, apexWorst = 0;
  for (size_t v = 0; v < p.positions.size(); ++v) {
    const Vec3d& q = p.positions[v];
    // On the surface: distance along the axis = r^2 / (4 f).
    const double r2 = q.x * q.x + q.z * q.z;
    EXPECT_NEAR(-q.y, r2 / (4 * focal), 1e-9);
    const Vec3d analytic = length(q) < 1e-12 ? Vec3d{0, 1, 0} * -1.0 : normalize(normalize(q - focus) - axis);
    const double err = 1 - std::abs(dot(analytic, p.normals[v]));
    (r2 < 1 ? apexWorst : worst) = std::max(r2 < 1 ? apexWorst : worst, err);
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(apexWorst, 1e-12);
  const Bounds3d b = p.bounds();
  EXPECT_NEAR(b.lo.y, -aperture * aperture / (4 * focal), 1e-9);
  EXPECT_NEAR(b.hi.x, aperture, 1e-9);
}

TEST(PartReport, JsonHasTheContractKeysAndDescribeSaysItInShort) {
  const std::string cache = testing::scratchDir("describe");
  setenv("XDG_CACHE_HOME", cache.c_str(), 1);
  auto model = importStep(testing::sampleLampPath(), testing::uncached(0.1, 10));
  ASSERT_TRUE(model.ok());
  const std::string json = formatPartJson(*model);
  EXPECT_NE(
      json.find("{\"name\":\"Lens_Outer\",\"path\":\"RearLamp/Lens_Outer\",\"color\":\"#C8102E\",\"layer\":\"LENS\","
                "\"triangles\":"),
      std::string::npos)
      << json;
  EXPECT_NE(json.find("\"closed\":true,\"bbox_mm\":[[-72.0000,-25.0000,-36.0000],[72.0000,-20.5"), std::string::npos)
      << json;
  auto shortForm = describeStep(testing::sampleLampPath(), true);
  ASSERT_TRUE(shortForm.ok()) << shortForm.error().toString();
  EXPECT_NE(shortForm->find("\"schema\":\"AUTOMOTIVE_DESIGN"), std::string::npos) << *shortForm;
  EXPECT_NE(shortForm->find("\"parts\":4,\"closed_parts\":3"), std::string::npos) << *shortForm;
  auto bad = describeStep(cache + "/missing.step", false);
  EXPECT_FALSE(bad.ok());
}

}  // namespace
}  // namespace lampyris::cad
