// Truncated or inconsistent EULUMDAT files: each gives its own message with file and line.
#include <gtest/gtest.h>

#include "lampyris/core/text.h"
#include "lampyris/photometry/eulumdat.h"

namespace lampyris {

namespace {

const std::string kSample = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/photometry/sample_11.ldt";

std::vector<std::string> sampleLines() {
  const std::string text = readWholeFile(kSample).value();
  std::vector<std::string> out;
  for (auto l : splitLines(text)) out.emplace_back(l);
  return out;
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

}  // namespace

TEST(EulumdatMalformed, EachProblemHasItsOwnMessage) {
  const auto base = sampleLines();
  ASSERT_EQ(base.size(), 362u);  // 26 + 6 + 10 + 24 + 37 + 7 × 37 (Isym 4)
  struct Case {
    const char* label;
    std::vector<std::string> lines;
    int line;
    const char* message;
  };
  auto with = [&](size_t lineNo, const std::string& text) {
    auto l = base;
    l[lineNo - 1] = text;
    return l;
  };
  auto truncated = base;
  truncated.resize(300);
  auto longer = base;
  longer.push_back("12");
  std::vector<Case> cases = {
      {"truncated", truncated, 300,
       "found end of file after 300 lines, expected 362 lines (26 header + 6 x 1 lamp sets"},
      {"too long", longer, 363, "found '12', expected end of file after 362 lines"},
      {"header only", std::vector<std::string>(base.begin(), base.begin() + 10), 10,
       "expected at least the 26 header lines"},
      {"Isym 5", with(3, "5"), 3, "expected the symmetry indicator Isym: an integer from 0 to 4"},
      {"Mc not a multiple of 4", with(4, "22"), 4, "found Mc = 22, expected a multiple of 4 for Isym 4"},
      {"negative Ng", with(6, "-37"), 6, "expected the number of intensities per C-plane Ng"},
      {"garbled intensity", with(200, "12x"), 200, "found '12x', expected an intensity (cd/klm) (a number)"},
      {"negative intensity", with(200, "-3"), 200, "expected an intensity >= 0"},
      {"C-angles not increasing", with(45, "0"), 45, "found C-angle 0 after 15, expected increasing angles"},
      {"zero lamp flux", with(29, "0"), 29, "expected a positive lamp flux"},
      {"garbled direct ratio", with(35, "n/a"), 35, "found 'n/a', expected direct ratio 3 of 10"},
  };
  for (const auto& c : cases) {
    auto r = parseEulumdat(join(c.lines), "bad.ldt");
    ASSERT_FALSE(r.ok()) << c.label;
    EXPECT_EQ(r.error().file, "bad.ldt") << c.label;
    EXPECT_EQ(r.error().line, c.line) << c.label << ": " << r.error().toString();
    EXPECT_NE(r.error().message.find(c.message), std::string::npos) << c.label << ": " << r.error().toString();
  }
  EXPECT_FALSE(parseEulumdat("", "empty.ldt").ok());
}

// A decimal comma, common in files from German-language tools, is read with a warning.
TEST(EulumdatMalformed, DecimalCommaIsReadWithAWarning) {
  auto lines = sampleLines();
  lines[32] = "0,5";    // line 33: the first direct ratio
  lines[199] = "12,5";  // line 200: an intensity
  auto r = parseEulumdat(join(lines), "comma.ldt");
  ASSERT_TRUE(r.ok()) << r.error().toString();
  ASSERT_FALSE(r->warnings.empty());
  EXPECT_NE(r->warnings.front().find("decimal comma"), std::string::npos);
  const auto plain = parseEulumdat(join(sampleLines()), "plain.ldt").value();
  const size_t i = 199 - (362 - 7 * 37);  // index of line 200 among the intensities
  EXPECT_DOUBLE_EQ(r->candela[i], 12.5 * plain.statedLumens / 1000);
}

}  // namespace lampyris
