// The YAML reader on its own: keys marked when read, unknown keys with their line, column and
// closest valid key, reported before the error they cause; numbers that are not finite and
// values of the wrong type refused with "found X, expected Y" at the value's position.
#include <gtest/gtest.h>

#include "lampyris/yaml/closest_key.h"
#include "lampyris/yaml/yaml_reader.h"

namespace lampyris {
namespace {

YAML::Node parsed(const std::string& text) {
  auto n = parseYaml(text, "t.yaml");
  EXPECT_TRUE(n.ok()) << n.error().toString();
  return n.ok() ? *n : YAML::Node();
}

TEST(ClosestKey, EditDistanceCountsSwapsAsOneAndIgnoresCase) {
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);
  EXPECT_EQ(editDistance("centre", "center"), 1);  // neighbours swapped
  EXPECT_EQ(editDistance("Flux_LM", "flux_lm"), 0);
  EXPECT_EQ(editDistance("", "abc"), 3);
}

struct Suggestion {
  const char* word;
  const char* expected;  // "" when no key is close enough
};

TEST(ClosestKey, SuggestsOnlyLikelyMisspellings) {
  const YamlKeys source{"name", "type", "position", "axis", "up", "emitter_mm", "flux_lm", "distribution", "spectrum"};
  const YamlKeys category{"category", "colours", "hv_min_cd", "max_cd", "max_d_cd", "maxima"};
  const struct {
    const YamlKeys& keys;
    Suggestion s;
  } cases[] = {
      {source, {"flux_lumen", "flux_lm"}}, {source, {"postion", "position"}}, {source, {"Spectrum", "spectrum"}},
      {source, {"emitter", "emitter_mm"}}, {source, {"colour", ""}},          {source, {"zzz", ""}},
      {category, {"hv_min", "hv_min_cd"}}, {category, {"maxcd", "max_cd"}},   {category, {"color", "colours"}},
  };
  for (const auto& c : cases) {
    const auto near = closestKey(c.s.word, c.keys);
    EXPECT_EQ(near ? std::string(*near) : "", c.s.expected) << c.s.word;
  }
}

TEST(YamlReader, MalformedYamlNamesLineAndColumn) {
  auto n = parseYaml("a: 1\nb: [1, 2\n", "bad.yaml");
  ASSERT_FALSE(n.ok());
  EXPECT_EQ(n.error().file, "bad.yaml");
  EXPECT_GT(n.error().line, 1);
  EXPECT_NE(n.error().message.find("found malformed YAML"), std::string::npos) << n.error().toString();
}

// A tab where YAML wants spaces: said so at its line and column, not as a map yaml-cpp cannot
// close; a tab inside a value is no error.
TEST(YamlReader, ATabInTheIndentationIsNamedAtItsLine) {
  auto n = parseYaml("version: 1\nsources:\n  - name: led\n\t  flux_lm: 6\n", "tabbed.yaml");
  ASSERT_FALSE(n.ok());
  EXPECT_EQ(n.error().line, 4) << n.error().toString();
  EXPECT_EQ(n.error().column, 1);
  EXPECT_NE(n.error().message.find("found a tab in the indentation, expected spaces"), std::string::npos)
      << n.error().toString();
  EXPECT_TRUE(parseYaml("name: \"a\tb\"\n", "ok.yaml").ok());
}

TEST(YamlReader, EveryKeyReadLeavesNothingToReport) {
  YamlContext ctx("t.yaml");
  auto m = YamlMap::from(parsed("a: 1\nb: two\n"), ctx, "test", {"a", "b", "c"});
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(*m->number("a"), 1);
  EXPECT_EQ(*m->string("b"), "two");
  EXPECT_EQ(*m->number("c", 7.0), 7);  // absent: the fallback
  m->finish();
  EXPECT_FALSE(ctx.hasKeyProblems());
  EXPECT_TRUE(ctx.check(Status{}).ok());
}

TEST(YamlReader, KeyAcceptedButNotReadIsReportedWithItsLine) {
  YamlContext ctx("t.yaml");
  auto m = YamlMap::from(parsed("peak_nm: 620\nfwhm_nm: 20\nblackbody_k: 5000\n"), ctx, "spectrum",
                         {"peak_nm", "fwhm_nm", "blackbody_k"});
  ASSERT_TRUE(m.ok());
  ASSERT_TRUE(m->number("peak_nm").ok());
  ASSERT_TRUE(m->number("fwhm_nm").ok());
  EXPECT_FALSE(ctx.hasKeyProblems());  // not before finish(): the reader may still read it
  m->finish();
  ASSERT_TRUE(ctx.hasKeyProblems());
  const Error e = ctx.keyProblems();
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.column, 1);
  EXPECT_EQ(e.message, "key 'blackbody_k' not used: it does not apply beside the other keys given");
}

TEST(YamlReader, UnknownKeyIsRecordedAtOnceWithLineColumnAndSuggestion) {
  YamlContext ctx("t.yaml");
  auto m = YamlMap::from(parsed("name: led\n  \nsrc: {flux_lumen: 100}\n"), ctx, "top", {"name", "src"});
  ASSERT_TRUE(m.ok());
  auto inner = m->map("src", {"flux_lm", "position"});
  ASSERT_TRUE(inner.ok());
  ASSERT_TRUE(ctx.hasKeyProblems());
  const Error e = ctx.keyProblems();
  EXPECT_EQ(e.toString(), "t.yaml:3:7: unknown key 'flux_lumen' (did you mean 'flux_lm'?)");
}

TEST(YamlReader, UnknownKeyWithNothingCloseListsTheValidKeys) {
  YamlContext ctx("t.yaml");
  ASSERT_TRUE(YamlMap::from(parsed("colour: red\n"), ctx, "a source", {"name", "flux_lm"}).ok());
  EXPECT_EQ(ctx.keyProblems().message, "unknown key 'colour', expected one of name, flux_lm");
}

TEST(YamlReader, SeveralKeysAreReportedTogetherInFileOrder) {
  YamlContext ctx("t.yaml");
  const YAML::Node root = parsed("outer:\n  maxcd: 1\n  hv_min: 2\n  status: S\nextra: 3\n");
  auto top = YamlMap::from(root, ctx, "top", {"outer"});  // 'extra' (line 5) found first
  ASSERT_TRUE(top.ok());
  auto outer = top->map("outer", {"hv_min_cd", "max_cd", "status"});
  ASSERT_TRUE(outer.ok());
  outer->finish();  // status not read
  const Error e = ctx.keyProblems();
  EXPECT_EQ(e.line, 2);  // the first in the file, not the first found
  EXPECT_EQ(e.message,
            "unknown keys 'maxcd' (line 2, did you mean 'max_cd'?), 'hv_min' (line 3, did you mean 'hv_min_cd'?), "
            "'extra' (line 5); "
            "key not used beside the other keys given: 'status' (line 4)");
}

TEST(YamlReader, UnknownKeyComesBeforeTheMissingKeyItCauses) {
  YamlContext ctx("t.yaml");
  auto m = YamlMap::from(parsed("flux_lumen: 100\n"), ctx, "a source", {"flux_lm"});
  ASSERT_TRUE(m.ok());
  auto flux = m->number("flux_lm");
  ASSERT_FALSE(flux.ok());
  EXPECT_EQ(flux.error().message, "missing key 'flux_lm'");
  const Status reported = ctx.check(Status(flux.error()));
  ASSERT_FALSE(reported.ok());
  EXPECT_EQ(reported.error().message, "unknown key 'flux_lumen' (did you mean 'flux_lm'?)");
  // Without key problems, check() passes the error through.
  YamlContext clean("u.yaml");
  EXPECT_EQ(clean.check(Status(flux.error())).error().message, "missing key 'flux_lm'");
  EXPECT_EQ(clean.check(Result<double>(2.0)).value(), 2.0);
}

struct BadValue {
  const char* yaml;         // the value of key `v`
  const char* kind;         // what is read: number, vec3, text, bool, int, list2
  const char* expectFound;  // the message
};

template <typename T>
Status statusOf(const Result<T>& r) {
  return r.ok() ? Status{} : Status(r.error());
}

Status readAs(YamlMap& m, const std::string& kind) {
  if (kind == "number") return statusOf(m.number("v"));
  if (kind == "vec3") return statusOf(m.vec3("v"));
  if (kind == "text") return statusOf(m.string("v"));
  if (kind == "bool") return statusOf(m.boolean("v", false));
  if (kind == "int") return statusOf(m.integer("v", 0));
  return statusOf(m.numbers("v", 2));
}

TEST(YamlReader, ValuesOfTheWrongKindOrNotFiniteAreRefusedAtTheValue) {
  const BadValue cases[] = {
      {".nan", "number", "found non-finite number '.nan' for 'v', expected a finite number"},
      {".inf", "number", "found non-finite number '.inf' for 'v', expected a finite number"},
      {"-.Inf", "number", "found non-finite number '-.Inf' for 'v', expected a finite number"},
      {"nan", "number", "found non-finite number 'nan' for 'v', expected a finite number"},
      {"inf", "number", "found non-finite number 'inf' for 'v', expected a finite number"},
      {"ten", "number", "found 'ten' for 'v', expected a number"},
      {"[1]", "number", "found a list for 'v', expected a number"},
      {"{a: 1}", "text", "found a mapping for 'v', expected text"},
      {"[1, 2]", "vec3", "found a list for 'v', expected a list of three numbers"},
      {"[1, .nan, 3]", "vec3", "found non-finite number '.nan' for 'v', expected a finite number"},
      {"[1, 2, 3]", "list2", "found a list for 'v', expected a list of 2 numbers"},
      {"maybe", "bool", "found 'maybe' for 'v', expected true or false"},
      {"2.5", "int", "found '2.5' for 'v', expected a whole number"},
      {"", "number", "found nothing for 'v', expected a number"},
  };
  for (const auto& c : cases) {
    YamlContext ctx("t.yaml");
    auto m = YamlMap::from(parsed(std::string("k: 1\nv: ") + c.yaml + "\n"), ctx, "test", {"k", "v"});
    ASSERT_TRUE(m.ok());
    const Status s = readAs(*m, c.kind);
    ASSERT_FALSE(s.ok()) << c.yaml;
    EXPECT_EQ(s.error().message, c.expectFound) << c.yaml;
    EXPECT_EQ(s.error().line, 2) << c.yaml;  // the value's line, not the mapping's
  }
}

TEST(YamlReader, NotAMappingIsRefusedWithWhatWasFound) {
  YamlContext ctx("t.yaml");
  auto m = YamlMap::from(parsed("- 1\n- 2\n"), ctx, "the scene", {"a"});
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message, "found a list for the scene, expected a mapping");
}

}  // namespace
}  // namespace lampyris
