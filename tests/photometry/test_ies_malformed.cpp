// Truncated, garbled or inconsistent IES text: each problem has its own message naming the file,
// the line and what was expected.
#include <gtest/gtest.h>

#include "lampyris/photometry/ies.h"

namespace lampyris {

namespace {

// A small valid file; the cases below each break one thing. Lines: 1 version, 2 keyword,
// 3 TILT, 4 counts, 5 ballast/watts, 6 vertical angles, 7 horizontal angles, 8 candela.
const std::string kValid =
    "IESNA:LM-63-2002\n"
    "[TEST] t\n"
    "TILT=NONE\n"
    "1 1000 1 3 1 1 2 0 0 0\n"
    "1 1 10\n"
    "0 45 90\n"
    "0\n"
    "100 50 0\n";

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = kValid;
  s.replace(s.find(from), from.size(), to);
  return s;
}

struct Case {
  const char* label;
  std::string text;
  int line;
  const char* message;  // substring
};

}  // namespace

TEST(IesMalformed, ValidBaseReads) {
  auto t = parseIes(kValid, "ok.ies");
  ASSERT_TRUE(t.ok()) << t.error().toString();
  EXPECT_EQ(t->candela, (std::vector<double>{100, 50, 0}));
}

TEST(IesMalformed, EachProblemHasItsOwnMessage) {
  const std::vector<Case> cases = {
      {"empty", "", 1, "found an empty file, expected an IES LM-63 header"},
      {"blank lines only", "\n \n", 1, "found an empty file"},
      {"no TILT line", "IESNA:LM-63-2002\n[TEST] t\n", 2, "expected a TILT= line"},
      {"TILT=INCLUDE", replaced("TILT=NONE", "TILT=INCLUDE"), 3, "found TILT=INCLUDE, expected TILT=NONE"},
      {"TILT file", replaced("TILT=NONE", "TILT=lamp.tlt"), 3, "separate tilt files are not supported"},
      {"truncated candela", replaced("100 50 0\n", "100 50\n"), 8, "found end of file, expected candela value 3 of 3"},
      {"truncated header numbers", replaced("1 1 10\n0 45 90\n0\n100 50 0\n", "1 1\n"), 5,
       "found end of file, expected the input watts"},
      {"non-numeric candela", replaced("100 50 0", "100 abc 0"), 8, "found 'abc', expected candela value 2 of 3"},
      {"non-numeric count", replaced("1 1000 1 3 1", "1 1000 1 three 1"), 4, "expected the number of vertical angles"},
      {"negative vertical count", replaced("1 1000 1 3 1", "1 1000 1 -3 1"), 4,
       "found -3, expected the number of vertical angles: an integer from 2 to 100000"},
      {"negative horizontal count", replaced("1 1000 1 3 1 1", "1 1000 1 3 -1 1"), 4,
       "expected the number of horizontal angles: an integer from 1"},
      {"zero lamps", replaced("1 1000 1 3", "0 1000 1 3"), 4, "expected the number of lamps"},
      {"photometric type 4", replaced("3 1 1 2 0", "3 1 4 2 0"), 4,
       "expected the photometric type (1 = C, 2 = B, 3 = A)"},
      {"zero multiplier", replaced("1 1000 1 3", "1 1000 0 3"), 4, "expected a positive candela multiplier"},
      {"angles not increasing", replaced("0 45 90", "0 45 30"), 6,
       "expected a vertical angle above 45 (angles must increase)"},
      {"negative candela", replaced("100 50 0", "100 -50 0"), 8, "expected a candela value >= 0"},
      {"extra values", replaced("100 50 0\n", "100 50 0\n7\n"), 9, "found '7' after the last of the 3 candela values"},
  };
  for (const Case& c : cases) {
    auto r = parseIes(c.text, "bad.ies");
    ASSERT_FALSE(r.ok()) << c.label;
    EXPECT_EQ(r.error().file, "bad.ies") << c.label;
    EXPECT_EQ(r.error().line, c.line) << c.label << ": " << r.error().toString();
    EXPECT_NE(r.error().message.find(c.message), std::string::npos) << c.label << ": " << r.error().toString();
  }
  // Horizontal angles 0…45 are no LM-63 type C symmetry: refused at the angles' line.
  const std::string octant = "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 2 2 1 2 0 0 0\n1 1 0\n0 90\n0 45\n1 1\n1 1\n";
  auto r = parseIes(octant, "bad.ies");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().line, 6) << r.error().toString();
  EXPECT_NE(r.error().message.find("the type C symmetries of LM-63"), std::string::npos) << r.error().toString();
}

// Garbled bytes (a binary file named .ies) are refused, not crashed on.
TEST(IesMalformed, BinaryGarbageIsRefused) {
  std::string junk;
  for (int i = 0; i < 512; ++i) junk += char((i * 37 + 11) % 256);
  auto r = parseIes(junk, "junk.ies");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().file, "junk.ies");
  EXPECT_GT(r.error().line, 0) << r.error().toString();
}

TEST(IesMalformed, MissingFileNamesThePath) {
  auto r = readIes("/nonexistent/lamp.ies");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().file, "/nonexistent/lamp.ies");
}

}  // namespace lampyris
