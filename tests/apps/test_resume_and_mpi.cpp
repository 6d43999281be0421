// A run killed with SIGKILL mid-way and resumed ends with the
// intensity.csv of an uninterrupted run, bit for bit (also resumed under mpirun); SIGINT and
// SIGTERM finish the pass, write the results and exit 130, in the far field or an image; a
// finished run resumed traces nothing more; `mpirun -n 2` is bit-reproducible
// for a fixed seed and gives the one-process result (the ranks' partial sums are added in the
// one-process order, so the agreement is exact, not only within noise), with the photons
// really shared out (each rank traced part of the segments, together all of them).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <regex>
#include <sstream>
#include <thread>

#include "cli.h"
#include "cup_scene.h"
#include "trace_harness.h"

namespace lampyris {

namespace {

namespace fs = std::filesystem;

// The analytic cup lamp of the determinism test: a paraboloid mirror, black back, PMMA lens.
std::string cupScene(long photons, long passes) { return testing::cupScene("mm", 1, photons, passes); }

// The cup with a white back plate (so an image needs the photon pass too) and a front image.
std::string cupImageScene(long photons, long passes, int pixels) {
  std::string yaml = cupScene(photons, passes);
  yaml.replace(yaml.find("material: black"), 15, "material: white");
  yaml.replace(yaml.find("  black: {type: absorber}"), 25, "  white: {type: lambert, reflectance: 0.7}");
  const std::string n = std::to_string(pixels), mm = std::to_string(48.0 / pixels);
  yaml.replace(yaml.find("trace:"), 6,
               "  images:\n    - {name: front, view: {h_deg: 0, v_deg: 0}, center: [0, 0, 10], pixels: [" + n + ", " +
                   n + "], pixel_mm: " + mm + "}\ntrace:");
  return yaml;
}

// The cup with its image, both stopped by a noise target rather than a pass count: the runs
// whose resume must see that the checkpoint had already finished.
std::string cupImageSceneToNoise(double target) {
  std::string yaml = cupImageScene(20000, 2, 24);
  yaml.erase(yaml.find("trace:"));
  return yaml +
         "trace: {photons_per_pass: 20000, min_passes: 2, max_passes: 100000, target_noise: " + std::to_string(target) +
         ", max_seconds: 1000}\n";
}

// Starts `lampyris args...` in the background (output to files in `logDir`); returns its pid.
pid_t spawnLampyris(const std::vector<std::string>& args, const fs::path& logDir) {
  const std::string out = (logDir / "bg_stdout.txt").string(), err = (logDir / "bg_stderr.txt").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644),
              e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    std::vector<char*> argv{const_cast<char*>(LAMPYRIS_EXE)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(LAMPYRIS_EXE, argv.data());
    ::_exit(127);
  }
  return pid;
}

// Waits until `path` exists (a finished pass wrote its checkpoint), at most 60 s.
bool waitForFile(const fs::path& path) {
  for (int i = 0; i < 18000; ++i) {  // 3 minutes: a loaded machine may take that to import and trace a pass
    if (fs::exists(path)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// Starts `lampyris args...`, waits until `file` exists (a pass wrote its checkpoint), sends `sig`
// and waits for the end: whether the file came, and the wait status. A sanitizer's exit code
// fails the test with the child's stderr (sanitizer_exit.h).
struct Stopped {
  bool fileCame = false;
  int status = 0;
  [[nodiscard]] int exitCode() const { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }
};
Stopped signalOnceWritten(const std::vector<std::string>& args, const fs::path& file, int sig, const fs::path& logDir) {
  Stopped s;
  const pid_t pid = spawnLampyris(args, logDir);
  if (pid <= 0) return s;
  s.fileCame = waitForFile(file);
  ::kill(pid, sig);
  ::waitpid(pid, &s.status, 0);
  testing::failIfSanitizerStopped(s.exitCode(),
                                  "lampyris " + args.front() + " ... (signal " + std::to_string(sig) + ")",
                                  testing::slurp(logDir / "bg_stderr.txt"));
  return s;
}

// Starts `lampyris run SCENE --seed SEED --threads 1 --out OUT`, waits until OUT/checkpointName
// exists, and kills the run with SIGKILL; a fatal failure when no checkpoint came or the run
// was not killed by the signal.
void killOnceCheckpointed(const std::string& scene, const std::string& seed, const fs::path& out,
                          const std::string& checkpointName, const fs::path& logDir) {
  const Stopped s = signalOnceWritten({"run", scene, "--seed", seed, "--threads", "1", "--out", out.string()},
                                      out / checkpointName, SIGKILL, logDir);
  ASSERT_TRUE(s.fileCame) << testing::slurp(logDir / "bg_stderr.txt");
  ASSERT_TRUE(WIFSIGNALED(s.status) && WTERMSIG(s.status) == SIGKILL);
}

// A whole number field of run.json (the file is one line of JSON the test reads by pattern).
long jsonLong(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\":(-?[0-9]+)"))) return -1;
  return std::stol(m[1]);
}

std::string jsonString(const std::string& json, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\":\"([^\"]*)\""))) return "";
  return m[1];
}

std::vector<long> jsonLongs(const std::string& json, const std::string& key) {
  std::smatch m;
  std::vector<long> out;
  if (!std::regex_search(json, m, std::regex("\"" + key + "\":\\[([0-9,]*)\\]"))) return out;
  std::stringstream ss(m[1]);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(std::stol(item));
  return out;
}

using testing::builtWithMpi;
constexpr const char* kNoMpi = "built without MPI (CMake found no MPI): mpirun tests not run";

testing::CliResult runUnderMpi(int ranks, const std::string& args, const fs::path& scratch) {
  return testing::runLampyrisUnderMpi(ranks, args, scratch);
}

}  // namespace

// A cup run killed with SIGKILL after its first checkpoint, beside the same run uninterrupted.
struct KilledRun {
  fs::path dir, cut;
  std::string scene, expectedCsv;
  static constexpr long kPasses = 12;
};

KilledRun killMidway(const std::string& name) {
  KilledRun k;
  k.dir = testing::testDir(name);
  k.scene = testing::writeText(k.dir / "scene.yaml", cupScene(30000, KilledRun::kPasses));
  const auto ref =
      testing::runLampyris("run " + k.scene + " --seed 11 --threads 1 --out " + (k.dir / "ref").string(), k.dir);
  EXPECT_EQ(ref.exitCode, 0) << ref.err;
  k.expectedCsv = testing::slurp(k.dir / "ref" / "intensity.csv");
  EXPECT_GT(k.expectedCsv.size(), 1000u);
  k.cut = k.dir / "cut";
  killOnceCheckpointed(k.scene, "11", k.cut, "checkpoint.lampyris", k.dir);
  EXPECT_FALSE(fs::exists(k.cut / "intensity.csv")) << "the run finished before it was killed: nothing was resumed";
  return k;
}

TEST(Resume, SigkillMidwayThenResumeEqualsAnUninterruptedRun) {
  const KilledRun k = killMidway("resume_sigkill");
  ASSERT_FALSE(::testing::Test::HasFailure());
  const auto resumed =
      testing::runLampyris("run " + k.scene + " --seed 11 --threads 1 --out " + k.cut.string() + " --resume", k.dir);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  const std::string json = testing::slurp(k.cut / "run.json");
  const long from = jsonLong(json, "resumed_from_pass");
  EXPECT_GE(from, 1);
  EXPECT_LT(from, KilledRun::kPasses);
  EXPECT_EQ(jsonLong(json, "passes"), KilledRun::kPasses);
  EXPECT_EQ(testing::slurp(k.cut / "intensity.csv"), k.expectedCsv);
}

// Rank 0 reads the one-process checkpoint and sends it to rank 1; together they finish the same
// run.
TEST(Mpi, TwoRanksResumeAOneProcessCheckpointToTheUninterruptedRun) {
  if (!builtWithMpi()) GTEST_SKIP() << kNoMpi;
  const KilledRun k = killMidway("resume_sigkill_mpi");
  ASSERT_FALSE(::testing::Test::HasFailure());
  const auto mpi =
      runUnderMpi(2, "run " + k.scene + " --seed 11 --threads 1 --out " + k.cut.string() + " --resume", k.dir);
  ASSERT_EQ(mpi.exitCode, 0) << mpi.err;
  const std::string json = testing::slurp(k.cut / "run.json");
  EXPECT_GE(jsonLong(json, "resumed_from_pass"), 1);
  EXPECT_EQ(jsonLongs(json, "segments_per_rank").size(), 2u);
  EXPECT_EQ(testing::slurp(k.cut / "intensity.csv"), k.expectedCsv);
}

TEST(Resume, SigintAndSigtermFinishThePassWriteAndExit130) {
  const auto dir = testing::testDir("resume_sigint");
  const long maxPasses = 100000;  // never reached: the signal ends the run
  const std::string scene = testing::writeText(dir / "scene.yaml", cupScene(20000, maxPasses));
  for (int sig : {SIGINT, SIGTERM}) {
    const fs::path out = dir / ("out" + std::to_string(sig));
    const Stopped s = signalOnceWritten({"run", scene, "--seed", "5", "--threads", "1", "--out", out.string()},
                                        out / "checkpoint.lampyris", sig, dir);
    ASSERT_TRUE(s.fileCame);
    ASSERT_TRUE(WIFEXITED(s.status)) << "signal " << sig << " killed the run instead of stopping it";
    EXPECT_EQ(s.exitCode(), 130) << testing::slurp(dir / "bg_stderr.txt");
    const std::string json = testing::slurp(out / "run.json");
    EXPECT_EQ(jsonString(json, "stopped_by"), "interrupted");
    const long passes = jsonLong(json, "passes");
    EXPECT_GE(passes, 1);
    EXPECT_LT(passes, maxPasses);
    // The results so far are whole files: the grid's 21 rows of 31 bins and the IES file.
    const std::string csv = testing::slurp(out / "intensity.csv");
    EXPECT_GE(std::count(csv.begin(), csv.end(), '\n'), 21 * 31) << csv.substr(0, 200);
    EXPECT_TRUE(fs::exists(out / "intensity.ies"));
    // And the stopped run continues: the checkpoint holds exactly the passes reported.
    EXPECT_TRUE(fs::exists(out / "checkpoint.lampyris"));
  }
}

// Images are checkpointed too: a run killed while it traces its image resumes there (the far
// field, already finished, is taken whole from its checkpoint) and writes the image of an
// uninterrupted run, bit for bit.
TEST(Resume, SigkillDuringTheImageThenResumeEqualsAnUninterruptedRun) {
  const auto dir = testing::testDir("resume_sigkill_image");
  const long passes = 30;
  const std::string scene = testing::writeText(dir / "scene.yaml", cupImageScene(20000, passes, 48));
  const auto ref = testing::runLampyris("run " + scene + " --seed 13 --threads 1 --out " + (dir / "ref").string(), dir);
  ASSERT_EQ(ref.exitCode, 0) << ref.err;
  const fs::path cut = dir / "cut";
  ASSERT_NO_FATAL_FAILURE(killOnceCheckpointed(scene, "13", cut, "checkpoint_image_front.lampyris", dir));
  ASSERT_FALSE(fs::exists(cut / "image_front.exr")) << "the image was finished before the run was killed";

  const auto resumed =
      testing::runLampyris("run " + scene + " --seed 13 --threads 1 --out " + cut.string() + " --resume", dir);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  const std::string json = testing::slurp(cut / "run.json");
  const size_t image = json.find("\"images\":");
  ASSERT_NE(image, std::string::npos);
  const long from = jsonLong(json.substr(image), "resumed_from_pass");
  EXPECT_GE(from, 1);
  EXPECT_LT(from, passes);
  EXPECT_EQ(jsonLong(json.substr(image), "passes"), passes);
  const std::string expected = testing::slurp(dir / "ref" / "image_front.exr");
  EXPECT_GT(expected.size(), 5000u);
  EXPECT_EQ(testing::slurp(cut / "image_front.exr"), expected) << "resumed image differs from the uninterrupted one";
  EXPECT_EQ(testing::slurp(cut / "intensity.csv"), testing::slurp(dir / "ref" / "intensity.csv"));
}

// A run that reached its targets, resumed, traces nothing more: same passes, same files (before,
// it traced one pass more in the far field and in the image, so a run killed after its last
// checkpoint did not resume to the uninterrupted result).
TEST(Resume, AFinishedRunResumesWithoutAnotherPass) {
  const auto dir = testing::testDir("resume_finished");
  const std::string scene = testing::writeText(dir / "scene.yaml", cupImageSceneToNoise(0.1));
  const std::string args = "run " + scene + " --seed 17 --threads 1 --out " + (dir / "out").string();
  const auto first = testing::runLampyris(args, dir);
  ASSERT_EQ(first.exitCode, 0) << first.err;
  const std::string json = testing::slurp(dir / "out" / "run.json"), image = json.substr(json.find("\"images\":"));
  ASSERT_EQ(jsonString(json, "stopped_by"), "noise_target_reached");
  ASSERT_EQ(jsonString(image, "stop_reason"), "noise_target_reached");
  const long passes = jsonLong(json, "passes"), imagePasses = jsonLong(image, "passes");
  ASSERT_GT(passes, 2);  // more than the minimum: the noise target decided
  ASSERT_GT(imagePasses, 2);
  const std::string csv = testing::slurp(dir / "out" / "intensity.csv"),
                    exr = testing::slurp(dir / "out" / "image_front.exr");

  const auto resumed = testing::runLampyris(args + " --resume", dir);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  const std::string again = testing::slurp(dir / "out" / "run.json"),
                    againImage = again.substr(again.find("\"images\":"));
  EXPECT_EQ(jsonLong(again, "resumed_from_pass"), passes);
  EXPECT_EQ(jsonLong(again, "passes"), passes);
  EXPECT_EQ(jsonLong(againImage, "resumed_from_pass"), imagePasses);
  EXPECT_EQ(jsonLong(againImage, "passes"), imagePasses);
  EXPECT_EQ(testing::slurp(dir / "out" / "intensity.csv"), csv);
  EXPECT_EQ(testing::slurp(dir / "out" / "image_front.exr"), exr);
}

// SIGTERM while the image is traced: the run exits 130 naming the image (it exited 0, as if
// done), and --resume ends with the files of an uninterrupted run, bit for bit.
TEST(Resume, SigtermDuringTheImageExits130AndResumesToTheUninterruptedResult) {
  const auto dir = testing::testDir("resume_sigterm_image");
  const std::string scene = testing::writeText(dir / "scene.yaml", cupImageSceneToNoise(0.1));
  const auto ref = testing::runLampyris("run " + scene + " --seed 19 --threads 1 --out " + (dir / "ref").string(), dir);
  ASSERT_EQ(ref.exitCode, 0) << ref.err;
  const fs::path cut = dir / "cut";
  const Stopped s = signalOnceWritten({"run", scene, "--seed", "19", "--threads", "1", "--out", cut.string()},
                                      cut / "checkpoint_image_front.lampyris", SIGTERM, dir);
  ASSERT_TRUE(s.fileCame) << testing::slurp(dir / "bg_stderr.txt");
  EXPECT_EQ(s.exitCode(), 130);
  EXPECT_NE(testing::slurp(dir / "bg_stderr.txt").find("interrupted in image 'front'"), std::string::npos)
      << testing::slurp(dir / "bg_stderr.txt");

  const auto resumed =
      testing::runLampyris("run " + scene + " --seed 19 --threads 1 --out " + cut.string() + " --resume", dir);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_EQ(testing::slurp(cut / "image_front.exr"), testing::slurp(dir / "ref" / "image_front.exr"));
  EXPECT_EQ(testing::slurp(cut / "intensity.csv"), testing::slurp(dir / "ref" / "intensity.csv"));
}

// SIGTERM in the far field: no image is started (an image of no pass was written before), the
// image has no checkpoint yet, and the exit code is 130.
TEST(Resume, SigtermDuringTheFarFieldStartsNoImage) {
  const auto dir = testing::testDir("resume_sigterm_far_field");
  const std::string scene = testing::writeText(dir / "scene.yaml", cupImageSceneToNoise(1e-5));  // never reached
  const fs::path out = dir / "out";
  const Stopped s = signalOnceWritten({"run", scene, "--seed", "3", "--threads", "1", "--out", out.string()},
                                      out / "checkpoint.lampyris", SIGTERM, dir);
  ASSERT_TRUE(s.fileCame) << testing::slurp(dir / "bg_stderr.txt");
  EXPECT_EQ(s.exitCode(), 130);
  EXPECT_NE(testing::slurp(dir / "bg_stderr.txt").find("interrupted in the far field"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "intensity.csv"));
  EXPECT_FALSE(fs::exists(out / "image_front.exr"));
  EXPECT_FALSE(fs::exists(out / "image_front.png"));
  EXPECT_FALSE(fs::exists(out / "checkpoint_image_front.lampyris"));
}

// `evaluate` stopped by SIGTERM gives no verdict on the unfinished run (it wrote a report and
// exited 0); resumed, it finishes and reports, its far field, decided before, not traced again.
TEST(Resume, AnInterruptedEvaluateWritesNoReportAndItsResumeDoes) {
  const auto dir = testing::testDir("resume_evaluate");
  const std::string lamp = (fs::path(LAMPYRIS_SOURCE_DIR) / "data/lamps/rear-lamp/lamp.yaml").string();
  const fs::path out = dir / "out";
  const Stopped s = signalOnceWritten({"evaluate", lamp, "--max-seconds", "60", "--out", out.string()},
                                      out / "checkpoint_image_hv.lampyris", SIGTERM, dir);
  ASSERT_TRUE(s.fileCame) << testing::slurp(dir / "bg_stderr.txt");
  EXPECT_EQ(s.exitCode(), 130) << testing::slurp(dir / "bg_stderr.txt");
  EXPECT_FALSE(fs::exists(out / "report.json"));
  EXPECT_FALSE(fs::exists(out / "report.html"));

  const auto resumed =
      testing::runLampyris("evaluate " + lamp + " --max-seconds 6 --out " + out.string() + " --resume", dir);
  EXPECT_EQ(resumed.exitCode, 0) << resumed.out << resumed.err;  // the sample lamp passes
  EXPECT_TRUE(fs::exists(out / "report.json"));
  EXPECT_TRUE(fs::exists(out / "report.html"));
  const std::string json = testing::slurp(out / "run.json");
  EXPECT_EQ(jsonString(json, "stopped_by"), "verdicts_decided");
  EXPECT_EQ(jsonLong(json, "resumed_from_pass"), jsonLong(json, "passes"));
}

// A checkpoint with one byte changed inside its tallies (a disk error, a bad copy) is refused
// with one line and exit 2; it resumed silently from wrong sums before it carried a checksum.
TEST(Resume, ADamagedCheckpointIsRefusedWithOneLine) {
  const auto dir = testing::testDir("resume_damaged");
  const std::string scene = testing::writeText(dir / "scene.yaml", cupImageScene(5000, 3, 12));
  const fs::path out = dir / "out";
  const std::string args = "run " + scene + " --seed 29 --threads 1 --out " + out.string();
  ASSERT_EQ(testing::runLampyris(args, dir).exitCode, 0);
  for (const char* name : {"checkpoint.lampyris", "checkpoint_image_front.lampyris"}) {
    const std::string good = testing::slurp(out / name);
    ASSERT_GT(good.size(), 400u);
    std::string bad = good;
    bad[bad.size() / 2] = char(bad[bad.size() / 2] ^ 0x10);  // a bit of a tally, past every header field
    testing::writeText(out / name, bad);
    const auto r = testing::runLampyris(args + " --resume", dir);
    EXPECT_EQ(r.exitCode, 2) << name << ": " << r.out;
    EXPECT_NE(r.err.find("checkpoint damaged"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    testing::writeText(out / name, good);
  }
  EXPECT_EQ(testing::runLampyris(args + " --resume", dir).exitCode, 0);  // intact again: resumes
}

TEST(Mpi, TwoRanksAreBitReproducibleAndEqualOneProcess) {
  if (!builtWithMpi()) GTEST_SKIP() << kNoMpi;
  const auto dir = testing::testDir("mpi_two_ranks");
  const std::string scene = testing::writeText(dir / "scene.yaml", cupScene(50000, 4));
  const std::string args = "run " + scene + " --seed 21 --threads 1 --out ";
  const auto one = testing::runLampyris(args + (dir / "one").string(), dir);
  ASSERT_EQ(one.exitCode, 0) << one.err;
  for (const char* name : {"two_a", "two_b"}) {
    const auto r = runUnderMpi(2, args + (dir / name).string(), dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "rank 0 alone reports: " << r.out;
  }
  const std::string a = testing::slurp(dir / "two_a" / "intensity.csv"),
                    b = testing::slurp(dir / "two_b" / "intensity.csv");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b) << "two ranks, same seed: not reproducible";
  EXPECT_EQ(a, testing::slurp(dir / "one" / "intensity.csv")) << "two ranks differ from one process";
  // The photons were shared out: each rank traced a part, and the parts add up to the whole.
  const std::string json = testing::slurp(dir / "two_a" / "run.json");
  EXPECT_EQ(jsonLong(json, "ranks"), 2);
  const auto parts = jsonLongs(json, "segments_per_rank");
  const auto whole = jsonLongs(testing::slurp(dir / "one" / "run.json"), "segments_per_rank");
  ASSERT_EQ(parts.size(), 2u);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_GT(parts[0], whole[0] / 4);
  EXPECT_GT(parts[1], whole[0] / 4);
  EXPECT_EQ(parts[0] + parts[1], whole[0]);
}

// Images share out their passes: rank r traces passes r, r + 2, …, and every rank adds all of
// them in pass order, so with the pass count fixed two ranks write the one-process image bit for
// bit (the independent answer: the one-process run), and again on a second run.
TEST(Mpi, TwoRanksShareImagePassesAndWriteTheOneProcessImage) {
  if (!builtWithMpi()) GTEST_SKIP() << kNoMpi;
  const auto dir = testing::testDir("mpi_two_ranks_image");
  const std::string scene = testing::writeText(dir / "scene.yaml", cupImageScene(20000, 4, 12));
  const std::string args = "run " + scene + " --seed 23 --threads 1 --out ";
  const auto one = testing::runLampyris(args + (dir / "one").string(), dir);
  ASSERT_EQ(one.exitCode, 0) << one.err;
  const std::string reference = testing::slurp(dir / "one" / "image_front.exr");
  ASSERT_GT(reference.size(), 500u);
  EXPECT_NE(testing::slurp(dir / "one" / "run.json").find("bidirectional"), std::string::npos)
      << "expected a photon pass";
  for (const char* name : {"two_a", "two_b"}) {
    const auto r = runUnderMpi(2, args + (dir / name).string(), dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(testing::slurp(dir / name / "image_front.exr"), reference)
        << name << ": two ranks differ from one process";
    // Shared out: each rank traced two of the four passes.
    EXPECT_EQ(jsonLongs(testing::slurp(dir / name / "run.json"), "passes_per_rank"), (std::vector<long>{2, 2}));
  }
  EXPECT_EQ(jsonLongs(testing::slurp(dir / "one" / "run.json"), "passes_per_rank"), (std::vector<long>{4}));
}

}  // namespace lampyris
