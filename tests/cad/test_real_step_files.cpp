// Acceptance 4: every file in tests/data/real/step imports or fails with a clear error; none
// crashes or hangs. Each import runs in a child process (cad_import_probe) with a time limit,
// at a coarse tessellation (0.5 mm, 20 deg) to keep the suite fast; the fine setting is tested
// on the sample lamp. The table says what each file must give, from what the file is
// (tests/data/real/SOURCES.md) rather than from what the importer happened to print.
#include <filesystem>
#include <set>

#include "cad_test_util.h"
#include "child_process.h"

namespace lampyris::cad {
namespace {

struct Expectation {
  const char* file;
  bool imports;
  int minParts;          // when it imports
  const char* errorHas;  // when it fails: a phrase the one-line error must contain
};

const Expectation kFiles[] = {
    {"as1-oc-214.stp", true, 18, ""},  // CAx-IF as1: 18 placed part instances
    {"bug24283_spheres.stp", true, 2, ""},
    {"bug25169_box-openshell.stp", true, 1, ""},  // a box as an OPEN_SHELL: sewn closed
    {"bug25381_test_assembly_invisible.step", true, 1, ""},
    {"bug27333_simple.stp", false, 0, "no solid, shell or face"},         // wireframe only
    {"bug31000_InSensitive.stp", true, 1, ""},                            // lower-case EndSec / End-ISO-10303-21
    {"bug32314_corrupted.stp", false, 0, "expected an entity instance"},  // mangled entities
    {"bug32745_pmi1.stp", true, 1, ""},
    // AP242 tessellated-only geometry: OpenCASCADE 7.6 does not translate TESSELLATED_SOLID.
    {"bug33638.stp", false, 0, "no solid, shell or face"},
    {"comments.p21", false, 0, "expected STEP AP203/AP214/AP242 geometry"},  // test schema
    {"dm1-id-214.stp", true, 7, ""},
    {"io1-cm-214.stp", true, 1, ""},  // crashes OCCT's sub-shape naming pass, which occt_session.cpp turns off
    {"red_cube_blue_cylinder.step", true, 2, ""},
    {"sg1-c5-214.stp", true, 1, ""},
    {"test_array_bounds_FAIL1.p21", false, 0, "expected STEP AP203/AP214/AP242 geometry"},
    {"trj2_io1-pe-203.stp", true, 1, ""},
    {"trj8_c2-pe-203.stp", true, 1, ""},        // one planar face (a surface model)
    {"s1-c5-214/s1-c5-214.stp", true, 11, ""},  // external references to 4 sub-assemblies
    {"s1-c5-214/FOOT.stp", true, 2, ""},
    {"s1-c5-214/FOOT_BACK_000.stp", true, 1, ""},
    {"s1-c5-214/FOOT_FRONT_000.stp", true, 1, ""},
    {"s1-c5-214/HEAD.stp", true, 2, ""},
    {"s1-c5-214/HEAD_BACK.stp", true, 1, ""},
    {"s1-c5-214/HEAD_FRONT.stp", true, 1, ""},
    {"s1-c5-214/MAINBODY.stp", true, 2, ""},
    {"s1-c5-214/MAINBODY_BACK.stp", true, 1, ""},
    {"s1-c5-214/MAINBODY_FRONT.stp", true, 1, ""},
    {"s1-c5-214/TAIL.stp", true, 3, ""},
    {"s1-c5-214/TAIL_MIDDLE_PART.stp", true, 1, ""},
    {"s1-c5-214/TAIL_TURBINE.stp", true, 1, ""},
};

constexpr double kTimeLimitSeconds = 60;

TEST(RealStepFiles, TheTableCoversEveryStepFileInTheFolder) {
  std::set<std::string> listed;
  for (const Expectation& e : kFiles) listed.insert(e.file);
  for (const auto& entry : std::filesystem::recursive_directory_iterator(testing::realStepDir())) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".stp" && ext != ".step" && ext != ".p21") continue;  // .log files are CATIA's notes
    const std::string rel = std::filesystem::relative(entry.path(), testing::realStepDir()).string();
    EXPECT_TRUE(listed.count(rel)) << rel << " is in the folder but not in the table";
  }
}

TEST(RealStepFiles, EachImportsOrFailsWithOneClearLineAndNoneCrashesOrHangs) {
  const std::string scratch = testing::scratchDir("real");
  for (const Expectation& e : kFiles) {
    const std::string path = testing::realStepDir() + "/" + e.file;
    const testing::ChildResult r = testing::runChild({CAD_IMPORT_PROBE, path, "0.5", "20"}, kTimeLimitSeconds, scratch);
    ASSERT_FALSE(r.timedOut) << e.file << " hangs";
    ASSERT_EQ(r.signal, 0) << e.file << " crashes: " << r.toString();
    if (e.imports) {
      ASSERT_EQ(r.exitCode, 0) << e.file << ": " << r.toString();
      int parts = 0;
      ASSERT_EQ(std::sscanf(r.out.c_str(), "parts=%d", &parts), 1) << r.out;
      EXPECT_GE(parts, e.minParts) << e.file;
    } else {
      ASSERT_EQ(r.exitCode, 2) << e.file << ": " << r.toString();
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << e.file << ": " << r.err;
      EXPECT_NE(r.err.find(path), std::string::npos) << e.file << ": the error must name the file: " << r.err;
      EXPECT_NE(r.err.find(e.errorHas), std::string::npos) << e.file << ": " << r.err;
    }
  }
}

}  // namespace
}  // namespace lampyris::cad
