// Acceptance 5: malformed input gives exit code 2 and one line naming the file and the problem,
// through the library, the probe and the `lampyris import` command.
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <STEPControl_Writer.hxx>
#include <TopoDS_Edge.hxx>

#include <fstream>
#include <random>

#include "cad_test_util.h"
#include "child_process.h"
#include "lampyris/core/text.h"

namespace lampyris::cad {
namespace {

struct Malformed {
  std::string name;
  std::string problem;  // phrase the error must contain
};

void writeBytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

std::string dropLineWith(const std::string& s, const std::string& what) {
  const size_t at = s.find(what);
  if (at == std::string::npos) return s;
  const size_t begin = s.rfind('\n', at) + 1, end = s.find(";", at) + 1;
  return s.substr(0, begin) + s.substr(end);
}

// Writes the malformed files into `dir`; returns them with the problem each must report.
std::vector<Malformed> makeMalformedFiles(const std::string& dir) {
  const auto lamp = readWholeFile(testing::sampleLampPath());
  EXPECT_TRUE(lamp.ok());
  const std::string good = lamp.ok() ? *lamp : "";
  writeBytes(dir + "/empty.step", "");
  writeBytes(dir + "/blank.step", " \n\r\n\t\n");
  writeBytes(dir + "/truncated.step", good.substr(0, good.size() * 2 / 5));
  writeBytes(dir + "/cut_after_entity.step", good.substr(0, good.find(";\n", good.size() / 2) + 2));
  writeBytes(dir + "/broken_header.step", replaced(good, "HEADER;", "HEADR;"));
  writeBytes(dir + "/no_magic.step", replaced(good, "ISO-10303-21;", "ISO-10303-12;"));
  writeBytes(dir + "/no_schema.step", dropLineWith(good, "FILE_SCHEMA"));
  writeBytes(dir + "/scene_as_step.step", "# the lamp's scene, given where its STEP was expected\nversion: 1\n");
  std::mt19937 rng(20240601);
  std::string junk(4096, '\0');
  for (char& c : junk) c = static_cast<char>(rng() & 0xff);
  writeBytes(dir + "/binary.step", junk);
  writeBytes(dir + "/binary_inside.step", replaced(good, "CARTESIAN_POINT", std::string("CARTESIAN\0POINT", 15)));
  STEPControl_Writer writer;  // a valid STEP with one edge and nothing to mesh
  writer.Transfer(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(10, 0, 0)).Edge(), STEPControl_AsIs);
  EXPECT_EQ(writer.Write((dir + "/no_solids.step").c_str()), IFSelect_RetDone);
  return {
      {"empty.step", "file is empty"},
      {"blank.step", "file is empty"},
      {"truncated.step", "truncated"},
      {"cut_after_entity.step", "without 'END-ISO-10303-21;' (truncated file?)"},
      {"broken_header.step", "found 'HEADR', expected 'HEADER;'"},
      {"no_magic.step", "expected 'ISO-10303-21;'"},
      {"no_schema.step", "no FILE_SCHEMA"},
      {"scene_as_step.step", "at the start, expected 'ISO-10303-21;': not a STEP Part 21 file"},
      {"binary.step", "found binary byte"},
      {"binary_inside.step", "found binary byte 0x00"},
      {"no_solids.step", "found no solid, shell or face"},
      {"does_not_exist.step", "file not found"},
  };
}

TEST(MalformedInput, LibraryReturnsAnErrorNamingFileAndProblem) {
  const std::string dir = testing::scratchDir("malformed-lib");
  for (const Malformed& m : makeMalformedFiles(dir)) {
    const std::string path = dir + "/" + m.name;
    auto model = importStep(path, testing::uncached(0.5, 20));
    ASSERT_FALSE(model.ok()) << m.name;
    EXPECT_EQ(model.error().file, path) << m.name;
    EXPECT_NE(model.error().message.find(m.problem), std::string::npos) << m.name << ": " << model.error().toString();
  }
}

void expectOneLineExit2(const std::vector<std::string>& command, const Malformed& m, const std::string& path,
                        const std::string& scratch) {
  const testing::ChildResult r = testing::runChild(command, 60, scratch);
  ASSERT_FALSE(r.timedOut) << m.name;
  ASSERT_EQ(r.signal, 0) << m.name << ": " << r.toString();
  EXPECT_EQ(r.exitCode, 2) << m.name << ": " << r.toString();
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << m.name << ": " << r.err;
  EXPECT_NE(r.err.find(path), std::string::npos) << m.name << ": " << r.err;
  EXPECT_NE(r.err.find(m.problem), std::string::npos) << m.name << ": " << r.err;
  EXPECT_TRUE(r.out.empty()) << m.name << ": no partial output expected, got " << r.out;
}

TEST(MalformedInput, ProbeExitsWithCode2AndOneLine) {
  const std::string dir = testing::scratchDir("malformed-probe");
  for (const Malformed& m : makeMalformedFiles(dir)) {
    const std::string path = dir + "/" + m.name;
    expectOneLineExit2({CAD_IMPORT_PROBE, path, "0.5", "20"}, m, path, dir);
  }
}

TEST(MalformedInput, LampyrisImportExitsWithCode2AndOneLine) {
  if (!std::filesystem::exists(LAMPYRIS_CLI)) GTEST_SKIP() << LAMPYRIS_CLI << " is not built";
  const std::string dir = testing::scratchDir("malformed-cli");
  for (const Malformed& m : makeMalformedFiles(dir)) {
    const std::string path = dir + "/" + m.name;
    expectOneLineExit2({LAMPYRIS_CLI, "import", path, "--json", "--no-cache", "--chordal", "0.5"}, m, path, dir);
  }
}

}  // namespace
}  // namespace lampyris::cad
