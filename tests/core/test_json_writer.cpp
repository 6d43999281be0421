#include <gtest/gtest.h>

#include <string>

#include "lampyris/core/json_writer.h"

namespace lampyris {

// jsonEscape is the one JSON string escaper of the program (run.json, report.json, --json).
TEST(JsonEscape, QuotesAndEscapesWhatJsonRequires) {
  EXPECT_EQ(jsonEscape(""), "\"\"");
  EXPECT_EQ(jsonEscape("lamp \"A\" \\ B"), "\"lamp \\\"A\\\" \\\\ B\"");
  EXPECT_EQ(jsonEscape("a\nb\rc\td"), "\"a\\nb\\rc\\td\"");
  EXPECT_EQ(jsonEscape(std::string("x\x01y\x1f", 4)), "\"x\\u0001y\\u001f\"");
  EXPECT_EQ(jsonEscape("Lichtstärke ≥ 0 cd/m²"), "\"Lichtstärke ≥ 0 cd/m²\"");  // UTF-8 as it is
}

TEST(JsonWriter, KeysAndValuesGoThroughJsonEscape) {
  JsonWriter j;
  j.beginObject().field("na\"me", "a\\b").endObject();
  EXPECT_EQ(j.str(), "{\"na\\\"me\":\"a\\\\b\"}");
}

}  // namespace lampyris
