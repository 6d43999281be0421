// The tessellation cache (a second import does not mesh again and gives the same model; other
// settings or other content miss; a damaged entry is ignored) and per-face colours from a real
// file whose colours sit on faces only.
#include <filesystem>
#include <fstream>

#include "cad_test_util.h"

namespace lampyris::cad {
namespace {

bool samePart(const Part& a, const Part& b) {
  if (a.faces.size() != b.faces.size()) return false;
  for (size_t i = 0; i < a.faces.size(); ++i) {
    const Face &x = a.faces[i], &y = b.faces[i];
    if (x.name != y.name || x.color != y.color || x.layer != y.layer || x.firstTriangle != y.firstTriangle ||
        x.triangleCount != y.triangleCount)
      return false;
  }
  return a.name == b.name && a.path == b.path && a.color == b.color && a.layer == b.layer &&
         a.positions == b.positions && a.normals == b.normals && a.triangles == b.triangles && a.weld == b.weld &&
         a.isSolid == b.isSolid && a.closed() == b.closed();
}

size_t entries(const std::string& dir) {
  size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.path().extension() == ".mesh";
  return n;
}

TEST(TessellationCache, SecondImportComesFromTheCacheAndIsIdentical) {
  const std::string dir = testing::scratchDir("cache");
  const std::string step = dir + "/lamp.step";
  std::filesystem::copy_file(testing::sampleLampPath(), step);
  ImportOptions options;
  options.tessellation = {0.1, 10};
  options.cacheDir = dir + "/cache";
  auto cold = importStep(step, options);
  ASSERT_TRUE(cold.ok()) << cold.error().toString();
  EXPECT_FALSE(cold->fromCache);
  EXPECT_EQ(entries(options.cacheDir), 1u);
  auto warm = importStep(step, options);
  ASSERT_TRUE(warm.ok()) << warm.error().toString();
  EXPECT_TRUE(warm->fromCache);
  ASSERT_EQ(warm->parts.size(), cold->parts.size());
  for (size_t i = 0; i < cold->parts.size(); ++i)
    EXPECT_TRUE(samePart(cold->parts[i], warm->parts[i])) << cold->parts[i].name;
  EXPECT_EQ(warm->sourceUnit, cold->sourceUnit);

  options.tessellation.chordalMm = 0.2;  // other settings: a new entry
  auto other = importStep(step, options);
  ASSERT_TRUE(other.ok());
  EXPECT_FALSE(other->fromCache);
  EXPECT_EQ(entries(options.cacheDir), 2u);

  options.useCache = false;  // bypassed
  auto bypass = importStep(step, options);
  ASSERT_TRUE(bypass.ok());
  EXPECT_FALSE(bypass->fromCache);

  // Same settings, edited content (a comment appended): a miss.
  options.useCache = true;
  options.tessellation.chordalMm = 0.1;
  std::ofstream(step, std::ios::app) << "/* edited */\n";
  auto edited = importStep(step, options);
  ASSERT_TRUE(edited.ok()) << edited.error().toString();
  EXPECT_FALSE(edited->fromCache);
}

// A multi-file assembly: editing a referenced file (not the top one) invalidates the entry.
TEST(TessellationCache, EditingAReferencedFileOfAnAssemblyMisses) {
  const std::string dir = testing::scratchDir("cache-external");
  const std::string copy = dir + "/s1";
  std::filesystem::copy(testing::realStepDir() + "/s1-c5-214", copy);
  for (const auto& e : std::filesystem::directory_iterator(copy))
    std::filesystem::permissions(e.path(), std::filesystem::perms::owner_write, std::filesystem::perm_options::add);
  ImportOptions options;
  options.tessellation = {0.5, 20};
  options.cacheDir = dir + "/cache";
  const std::string top = copy + "/s1-c5-214.stp";
  auto cold = importStep(top, options);
  ASSERT_TRUE(cold.ok()) << cold.error().toString();
  EXPECT_FALSE(cold->externalFiles.empty());
  auto warm = importStep(top, options);
  ASSERT_TRUE(warm.ok());
  EXPECT_TRUE(warm->fromCache);
  std::ofstream(copy + "/FOOT.stp", std::ios::app) << "/* edited */\n";
  auto edited = importStep(top, options);
  ASSERT_TRUE(edited.ok()) << edited.error().toString();
  EXPECT_FALSE(edited->fromCache);
}

TEST(TessellationCache, ADamagedEntryIsIgnoredAndRewritten) {
  const std::string dir = testing::scratchDir("cache-damaged");
  ImportOptions options;
  options.tessellation = {0.2, 10};
  options.cacheDir = dir;
  ASSERT_TRUE(importStep(testing::sampleLampPath(), options).ok());
  for (const auto& e : std::filesystem::directory_iterator(dir)) std::filesystem::resize_file(e.path(), 100);
  auto again = importStep(testing::sampleLampPath(), options);
  ASSERT_TRUE(again.ok()) << again.error().toString();
  EXPECT_FALSE(again->fromCache);
  auto third = importStep(testing::sampleLampPath(), options);
  ASSERT_TRUE(third.ok());
  EXPECT_TRUE(third->fromCache);
}

// red_cube_blue_cylinder.step (CadQuery): COLOUR_RGB on the faces, none on the products. The
// expected hex is round(255 x value) of the file's COLOUR_RGB entities: (0.8666667, 0.3215686,
// 0.1568628) on the cube's 6 faces, (0.2313726, 0.3803922, 0.7058824) on the cylinder's 3.
TEST(FaceColours, ColoursOnFacesOnlyReachEveryFace) {
  auto model = importStep(testing::realStepDir() + "/red_cube_blue_cylinder.step", testing::uncached(0.5, 20));
  ASSERT_TRUE(model.ok()) << model.error().toString();
  const Part* cube = testing::findPart(*model, "red_cube");
  const Part* cylinder = testing::findPart(*model, "blue_cylinder");
  ASSERT_NE(cube, nullptr);
  ASSERT_NE(cylinder, nullptr);
  EXPECT_EQ(cube->faces.size(), 6u);
  EXPECT_EQ(cylinder->faces.size(), 3u);
  EXPECT_FALSE(cube->color.has_value());
  for (const Face& f : cube->faces) EXPECT_EQ(f.color ? toHex(*f.color) : "none", "#DD5228");
  for (const Face& f : cylinder->faces) EXPECT_EQ(f.color ? toHex(*f.color) : "none", "#3B61B4");
}

}  // namespace
}  // namespace lampyris::cad
