// The conventions every command answers the same way (apps/lampyris/main.cpp): `--help`, `-h`
// and `lampyris help CMD` print the command's usage on stdout with exit 0 (not "unknown option");
// `--version`, alone or after any command, prints the version with exit 0; an unknown command
// given to help is refused with exit 2 and one line.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "test_dir.h"

namespace lampyris {
namespace {

// The commands `lampyris --help` lists, one "  lampyris NAME ..." line each.
std::vector<std::string> listedCommands(const std::string& text) {
  std::vector<std::string> names;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("  lampyris ", 0) == 0) names.push_back(line.substr(11, line.find(' ', 11) - 11));
  return names;
}

TEST(CliConventions, EveryCommandAnswersHelpAndVersion) {
  const auto dir = testing::testDir("cli_conventions");
  const auto list = testing::runLampyris("--help", dir);
  ASSERT_EQ(list.exitCode, 0) << list.err;
  const std::vector<std::string> names = listedCommands(list.out);
  ASSERT_GE(names.size(), 8u) << list.out;
  const auto version = testing::runLampyris("--version", dir);
  ASSERT_EQ(version.exitCode, 0);
  EXPECT_TRUE(std::regex_match(version.out, std::regex("lampyris [0-9]+\\.[0-9]+\\.[0-9]+\n"))) << version.out;
  for (const std::string& name : names) {
    for (const char* flag : {"--help", "-h"}) {
      const auto h = testing::runLampyris(name + " " + flag, dir);
      EXPECT_EQ(h.exitCode, 0) << name << " " << flag << ": " << h.err;
      EXPECT_EQ(h.out.rfind("usage: lampyris " + name, 0), 0u) << name << " " << flag << ": " << h.out;
      EXPECT_EQ(h.err, "") << name;
    }
    const auto viaHelp = testing::runLampyris("help " + name, dir);
    EXPECT_EQ(viaHelp.exitCode, 0);
    EXPECT_EQ(viaHelp.out, testing::runLampyris(name + " --help", dir).out) << name;
    // After other arguments too: nothing is read or written.
    const auto late = testing::runLampyris(name + " scene.yaml --out never --help", dir);
    EXPECT_EQ(late.exitCode, 0) << name;
    EXPECT_FALSE(std::filesystem::exists(dir / "never")) << name;
    const auto v = testing::runLampyris(name + " --version", dir);
    EXPECT_EQ(v.exitCode, 0) << name;
    EXPECT_EQ(v.out, version.out) << name;
  }
}

TEST(CliConventions, HelpOnAnUnknownCommandIsRefusedWithOneLine) {
  const auto dir = testing::testDir("cli_conventions_unknown");
  const auto r = testing::runLampyris("help nosuch", dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("lampyris: help: unknown command 'nosuch'"), std::string::npos) << r.err;
  const auto bare = testing::runLampyris("", dir);
  EXPECT_EQ(bare.exitCode, 2) << "no command at all is bad input";
}

}  // namespace
}  // namespace lampyris
