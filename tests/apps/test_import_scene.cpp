// `lampyris import LAMP.step --scene SCENE`: the materials the scene's assign rules give each
// part of the sample lamp (rules: name Lens* → red_pmma, colour #C8C8C8 → aluminium, layer
// ELECTRONICS → pcb, default housing_black).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "cli.h"
#include "trace_harness.h"

namespace lampyris {

TEST(ImportWithScene, AssignRulesGiveEachPartItsMaterial) {
  const auto dir = testing::testDir("import_scene");
  const std::string lamp = std::string(LAMPYRIS_SOURCE_DIR) + "/data/lamps/rear-lamp/";
  const auto r = testing::runLampyris("import " + lamp + "lamp.step --json --scene " + lamp + "lamp.yaml", dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const YAML::Node doc = YAML::Load(r.out);
  ASSERT_TRUE(doc["parts"].IsSequence());
  const YAML::Node m = doc["materials"];
  const std::pair<const char*, const char*> expected[] = {{"RearLamp/Lens_Outer", "red_pmma"},
                                                          {"RearLamp/Reflector", "aluminium"},
                                                          {"RearLamp/LED_Board", "pcb"},
                                                          {"RearLamp/Housing", "housing_black"}};
  for (const auto& [part, material] : expected) {
    ASSERT_TRUE(m[part]) << part;
    EXPECT_EQ(m[part].size(), 1u) << part;
    EXPECT_TRUE(m[part][material]) << part << " should be " << material;
  }
}

}  // namespace lampyris
