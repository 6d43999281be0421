// What the loader builds from geometry items, checked on the Scene against hand-worked
// positions: the transform's order (scale, then rotate_deg about x, then y, then z, all about
// the world axes, then translate), units, materials per triangle and closedness.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "scene_files.h"

namespace lampyris {
namespace {

// Every scene needs a source; this one plays no part in what is checked.
const std::string kLed =
    "sources:\n  - {name: led, position: [0, 0, 50], axis: [0, 0, -1], flux_lm: 1, distribution: lambertian, spectrum: "
    "{peak_nm: 550, fwhm_nm: 20}}\n";

std::string plate(const std::string& transform) {
  return "version: 1\n"
         "geometry:\n  - {name: plate, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], "
         "size: [2, 4]},\n"
         "     material: white, transform: " +
         transform +
         "}\n"
         "materials:\n  white: {type: lambert, reflectance: 0.5}\n" +
         kLed;
}

void expectNear(const Vec3d& got, const Vec3d& expected, const std::string& what) {
  EXPECT_NEAR(length(got - expected), 0, 1e-9)
      << what << ": got " << got.toString() << ", expected " << expected.toString();
}

// The rectangle's corners (±1, ±2, 0) (w = 2 along right = up × normal = +x, h = 4 along +y),
// scaled by 2: (±2, ±4, 0). About x by 90°: (x, y, z) → (x, −z, y), so (x, y, 0) → (x, 0, y);
// then about y by 90°: (x, y, z) → (z, y, −x), so → (y, 0, −x); then +10 along x. Corner
// (−1, −2) lands at (6, 0, 2), (1, −2) at (6, 0, −2), (1, 2) at (14, 0, −2), (−1, 2) at
// (14, 0, 2); the normal +z turns to −y. Rotating about y first would put the plate in the
// plane x = 10 instead.
TEST(LoaderGeometry, RotateDegTurnsAboutXThenYThenZAfterScaleBeforeTranslate) {
  const auto scene = testing::loadInlineScene(testing::testDir("loader_rotation_order"),
                                              plate("{translate: [10, 0, 0], rotate_deg: [90, 90, 0], scale: 2}"));
  ASSERT_TRUE(scene);
  ASSERT_EQ(scene->parts.size(), 1u);
  const Part& p = scene->parts[0];
  ASSERT_EQ(p.positions.size(), 4u);
  const Vec3d expected[4] = {{6, 0, 2}, {6, 0, -2}, {14, 0, -2}, {14, 0, 2}};
  for (int i = 0; i < 4; ++i) expectNear(p.positions[size_t(i)], expected[i], "corner " + std::to_string(i));
  for (const Vec3d& n : p.normals) expectNear(n, {0, -1, 0}, "shading normal");
  for (const auto& t : p.triangles) {
    const Vec3d ng = normalize(cross(p.positions[t[1]] - p.positions[t[0]], p.positions[t[2]] - p.positions[t[0]]));
    expectNear(ng, {0, -1, 0}, "winding normal");
  }
}

// The third angle turns about z last: [0, 90, 90] takes the plate's normal +z to +x (about y),
// then to +y (about z); the corner (2, 4, 0) goes (0, 4, −2) then (−4, 0, −2).
TEST(LoaderGeometry, RotateDegTurnsAboutZLast) {
  const auto scene =
      testing::loadInlineScene(testing::testDir("loader_rotation_z"), plate("{rotate_deg: [0, 90, 90], scale: 2}"));
  ASSERT_TRUE(scene);
  const Part& p = scene->parts[0];
  expectNear(p.positions[2], {-4, 0, -2}, "corner (1, 2)");
  for (const Vec3d& n : p.normals) expectNear(n, {0, 1, 0}, "shading normal");
}

// units: m scales every length of the file (shape and translation) to mm once.
TEST(LoaderGeometry, MetresAreMillimetresTimesAThousand) {
  const auto scene = testing::loadInlineScene(
      testing::testDir("loader_units"),
      "version: 1\nunits: m\n"
      "geometry:\n  - {name: block, shape: {type: box, min: [0.1, 0, 0], max: [0.11, 0.01, 0.02]}, material: glass,\n"
      "     transform: {translate: [0, 0.02, 0]}}\n"
      "materials:\n  glass: {type: dielectric, ior: 1.5}\n" +
          kLed);
  ASSERT_TRUE(scene);
  EXPECT_EQ(scene->fileUnitMm, 1000);
  const Bounds3d b = scene->parts[0].bounds();
  expectNear(b.lo, {100, 20, 0}, "lower corner");
  expectNear(b.hi, {110, 30, 20}, "upper corner");
  EXPECT_TRUE(scene->parts[0].closed);
}

// Each triangle carries the index of its item's material; solids are closed, surfaces not; a
// dielectric on an open surface is refused, naming the part.
TEST(LoaderGeometry, MaterialsPerTriangleAndClosedness) {
  const auto scene = testing::loadInlineScene(
      testing::testDir("loader_materials"),
      "version: 1\n"
      "geometry:\n"
      "  - {name: cube, shape: {type: box, min: [0, 0, 0], max: [1, 2, 3]}, material: glass}\n"
      "  - {name: disc, shape: {type: disk, center: [0, 0, 5], normal: [0, 0, 1], radius: 2}, material: white}\n"
      "materials:\n  white: {type: lambert, reflectance: 0.5}\n  glass: {type: dielectric, ior: 1.5}\n" +
          kLed);
  ASSERT_TRUE(scene);
  ASSERT_EQ(scene->parts.size(), 2u);
  const auto materialNamed = [&](const std::string& n) {
    for (size_t i = 0; i < scene->materials.size(); ++i)
      if (scene->materials[i]->name == n) return uint32_t(i);
    return UINT32_MAX;
  };
  EXPECT_EQ(scene->parts[0].triangles.size(), 12u);
  for (uint32_t m : scene->parts[0].triangleMaterial) EXPECT_EQ(m, materialNamed("glass"));
  for (uint32_t m : scene->parts[1].triangleMaterial) EXPECT_EQ(m, materialNamed("white"));
  EXPECT_TRUE(scene->parts[0].closed);
  EXPECT_FALSE(scene->parts[1].closed);
  expectNear(scene->parts[0].bounds().hi, {1, 2, 3}, "box");

  auto open = loadScene(testing::writeText(testing::testDir("loader_open_dielectric") / "scene.yaml",
                                           "version: 1\ngeometry:\n  - {name: sheet, shape: {type: disk, center: [0, "
                                           "0, 0], normal: [0, 0, 1], radius: 2}, material: glass}\n"
                                           "materials:\n  glass: {type: dielectric, ior: 1.5}\n" +
                                               kLed));
  ASSERT_FALSE(open.ok());
  EXPECT_NE(open.error().toString().find("part 'sheet' has dielectric material 'glass'"), std::string::npos)
      << open.error().toString();
}

}  // namespace
}  // namespace lampyris
