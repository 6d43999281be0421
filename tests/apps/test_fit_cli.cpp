// `lampyris fit` writes where --out says: a folder that does not exist yet is made first (a
// user's `--out fits/new/f.fit.yaml`), and one that cannot be made is refused with exit 2 and
// one line before any fitting.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "cli.h"
#include "test_dir.h"

namespace lampyris {
namespace {

namespace fs = std::filesystem;

const std::string kTable = std::string(LAMPYRIS_TEST_DATA_DIR) + "/closed_form_bsdf/lambert_abg.csv";

TEST(FitCli, MakesTheFolderOfItsOutputFirst) {
  const auto dir = testing::testDir("fit_cli_new_folder");
  const auto r = testing::runLampyris(
      "fit " + kTable + " --model lambert+abg --max-iterations 50 --out " + (dir / "fits/new/f.fit.yaml").string(),
      dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "fits/new/f.fit.yaml"));
  EXPECT_TRUE(fs::exists(dir / "fits/new/f.fit.svg"));
}

TEST(FitCli, AFolderThatCannotBeMadeIsRefusedBeforeFitting) {
  const auto dir = testing::testDir("fit_cli_bad_folder");
  testing::writeText(dir / "plain.txt", "a file, not a folder\n");
  const auto r = testing::runLampyris(
      "fit " + kTable + " --model lambert+abg --out " + (dir / "plain.txt/sub/f.fit.yaml").string(), dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("fit: --out: cannot create the folder"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
}  // namespace lampyris
