// The material types of the scene file: each analytic type loads with its BSDF, and the loader's
// and the BSDF factory's refusals keep their messages (the unknown type lists every type).
#include <gtest/gtest.h>

#include "scene_text.h"

namespace lampyris {
namespace {

using testing::loadSceneText;

std::string sceneWith(const std::string& material) {
  return "version: 1\nunits: mm\nmaterials:\n  m: " + material +
         "\n"
         "geometry:\n"
         "  - {name: back, shape: {type: box, min: [-5, -5, 5], max: [5, 5, 7]}, material: m}\n"
         "sources:\n"
         "  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], emitter_mm: [1, 1], flux_lm: 10, "
         "distribution: lambertian, spectrum: {peak_nm: 620, fwhm_nm: 20}}\n";
}

TEST(LoaderMaterials, EveryAnalyticTypeLoadsWithItsBsdf) {
  const char* const materials[] = {
      "{type: lambert, reflectance: 0.8}",         "{type: lambert, reflectance: 0.4, transmittance: 0.5}",
      "{type: mirror, reflectance: 0.9}",          "{type: abg, A: 0.01, B: 0.001, g: 2}",
      "{type: ggx, alpha: 0.2, reflectance: 0.9}", "{type: dielectric, ior: 1.49}",
      "{type: dielectric, ior: 1.49, alpha: 0.1}",
  };
  int index = 0;
  for (const char* material : materials) {
    SCOPED_TRACE(material);
    auto s = loadSceneText("material" + std::to_string(index++), sceneWith(material));
    ASSERT_TRUE(s.ok()) << s.error().toString();
    ASSERT_EQ(s->materials.size(), 1u);
    EXPECT_NE(s->materials[0]->bsdf, nullptr);
  }
  auto absorber = loadSceneText("absorber", sceneWith("{type: absorber}"));
  EXPECT_TRUE(absorber.ok()) << absorber.error().toString();
}

TEST(LoaderMaterials, RefusalsKeepTheirMessagesAndLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"{type: metal}",
       "material 'm': found type 'metal', expected absorber, lambert, mirror, dielectric, abg, ggx, measured or "
       "fitted"},
      {"{type: mirror}", "material 'm': missing key 'reflectance'"},
      {"{type: lambert, reflectance: 0.7, transmittance: 0.5}",
       "material 'm': reflectance + transmittance exceed 1, expected an energy-conserving diffuser"},
      {"{type: abg, A: 0.01, B: 0.001, g: 2, specular: 1.5}",
       "material 'm': found specular 1.5, expected a fraction in [0, 1]"},
  };
  int index = 0;
  for (const auto& [material, message] : cases) {
    SCOPED_TRACE(material);
    auto s = loadSceneText("bad-material" + std::to_string(index++), sceneWith(material));
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().message, message);
    EXPECT_EQ(s.error().line, 4);
  }
}

}  // namespace
}  // namespace lampyris
