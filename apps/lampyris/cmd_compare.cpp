// `lampyris compare MEASURED.(ies|ldt) RESULTS_DIR --out DIR [--rotate-h DEG] [--rotate-v DEG]
// [--confidence P]`: a goniophotometer file of the built lamp held against the simulation in an
// `evaluate` output folder (its report.json names the regulation, intensity.csv and run.json give
// the far field and its noise). Writes DIR/compare.json and DIR/compare.html (docs/cli.md,
// "compare"), each whole or not at all: both isocandela plots, the ratio simulated / measured per
// bin, each test point with both values and both verdicts, both fluxes, the axes' alignment.
// Exit codes: 0 written, 2 bad input.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "command.h"
#include "lampyris/core/text.h"
#include "lampyris/photometry/eulumdat.h"
#include "lampyris/photometry/ies.h"
#include "lampyris/regulation/compare.h"
#include "lampyris/run/results_dir.h"
#include "lampyris/run/version.h"

namespace lampyris::app {

namespace {

namespace fs = std::filesystem;
using namespace lampyris::regulation;

const char* kUsage =
    "compare MEASURED.(ies|ldt) RESULTS_DIR --out DIR [--rotate-h DEG] [--rotate-v DEG] [--confidence P]";

// The measured file by its extension (.ies, .ldt; any case).
Result<PhotometricTable> readMeasured(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".ies") return readIes(path);
  if (ext == ".ldt") return readEulumdat(path);
  return makeError(path, 0, "found extension '" + ext + "', expected a measured file .ies (LM-63) or .ldt (EULUMDAT)");
}

Result<double> angleOption(const Args& a, const std::string& flag) {
  if (!a.has(flag)) return 0.0;
  const auto v = parseDouble(a.get(flag));
  if (!v || !std::isfinite(*v) || std::abs(*v) > 180)
    return Error{"", 0, 0, "compare: found " + flag + " " + a.get(flag) + ", expected an angle in [-180, 180] deg"};
  return *v;
}

Result<CheckOptions> checkOptions(const Args& a) {
  CheckOptions o;
  if (!a.has("--confidence")) return o;
  const auto c = parseDouble(a.get("--confidence"));
  if (!c || !(*c > 0 && *c < 1))
    return Error{"", 0, 0, "compare: found --confidence " + a.get("--confidence") + ", expected a number in (0, 1)"};
  o.confidence = *c;
  return o;
}

Status makeOutDir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    return makeError(dir, 0,
                     "found a directory that cannot be created (" + ec.message() + "), expected a writable --out");
  return {};
}

int runCompare(const std::vector<std::string>& args) {
  auto parsed = Args::parse(args, {"--out", "--rotate-h", "--rotate-v", "--confidence"}, {});
  if (!parsed) return fail(parsed.error());
  const Args& a = *parsed;
  if (a.positional().size() != 2 || !a.has("--out"))
    return fail("compare: found " + std::to_string(a.positional().size()) + " arguments" +
                (a.has("--out") ? "" : " and no --out") + ", expected lampyris " + kUsage);
  const std::string measuredPath = a.positional()[0], resultsDir = a.positional()[1], outDir = a.get("--out");
  auto rotH = angleOption(a, "--rotate-h");
  if (!rotH) return fail(rotH.error());
  auto rotV = angleOption(a, "--rotate-v");
  if (!rotV) return fail(rotV.error());
  auto options = checkOptions(a);
  if (!options) return fail(options.error());
  auto table = readMeasured(measuredPath);
  if (!table) return fail(table.error());
  auto results = readEvaluatedResults(resultsDir);
  if (!results) return fail(results.error());
  auto reg = loadRegulation(results->request, defaultRegulationsDir());
  if (!reg) return fail(reg.error().withContext(resultsDir + "/report.json"));
  auto comparison = compareWithMeasurement(*reg, *table, results->grid, {*rotH, *rotV}, *options);
  if (!comparison) return fail(comparison.error().withContext(resultsDir + "/intensity.csv"));
  if (Status s = makeOutDir(outDir); !s) return fail(s.error());
  const std::vector<std::pair<std::string, std::string>> context = {
      {"command", "lampyris compare"},
      {"lampyris_version", kLampyrisVersion},
      {"measured_file", measuredPath},
      {"results", resultsDir},
      {"report_verdict", results->reportVerdict},
      {"measurement", "read at the simulation's bin centres; no measurement uncertainty; no colour"}};
  if (Status s = writeCompareFiles(outDir, *comparison, context); !s) return fail(s.error());
  std::printf("measured %s, simulated %s; %zu test points; flux %.4g lm measured, %.4g lm simulated in the grid (%s)\n",
              toString(comparison->measuredVerdicts.verdict).c_str(),
              toString(comparison->simulatedVerdicts.verdict).c_str(), comparison->points.size(),
              comparison->measuredInGridLm, comparison->simulatedInGridLm, (outDir + "/compare.html").c_str());
  return kExitOk;
}

const CommandRegistration kCompare{
    {"compare", std::string(kUsage) + "   hold a measured file against an evaluate output folder", runCompare}};

}  // namespace

}  // namespace lampyris::app
