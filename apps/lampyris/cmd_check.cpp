// `lampyris check`: checks an intensity table against a regulation and writes report.json and
// report.html (docs/scene-file.md, "Output files"). Three forms:
//   check --ies FILE | --ldt FILE --standard STD --function F [--category C] [--color COLOUR] --out DIR
//       a measured goniophotometer file; with --results DIR also compares the simulation's
//       intensity.csv in DIR with the measurement point by point (comparison.csv).
//   check --results DIR --standard STD --function F [...] [--out DIR]
//       re-checks finished results (DIR/intensity.csv); the report goes to --out, default DIR.
//   check --results DIR --scene SCENE
//       the regulation from the scene's `regulation:` block and the CSV's convention from its
//       intensity detector; explicit --standard/--function/... override the block.
// Variant options: --mounting normal|low|high, --outboard right|left (which H side is
// outboard: right = +H), --marked-d, --confidence P (default 0.95), --convention of the CSV.
// Regulation data: the compiled-in data/regulations, or $LAMPYRIS_DATA_DIR/regulations.
// Exit codes: 0 every point passes, 1 a check fails or is undecided, 2 bad input.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "command.h"
#include "lampyris/core/text.h"
#include "lampyris/photometry/eulumdat.h"
#include "lampyris/photometry/ies.h"
#include "lampyris/regulation/checker.h"
#include "lampyris/regulation/measured.h"
#include "lampyris/regulation/report.h"
#include "lampyris/run/report_images.h"
#include "lampyris/run/version.h"
#include "lampyris/scene/scene.h"

namespace lampyris::app {

namespace {

namespace fs = std::filesystem;
using namespace lampyris::regulation;

const char* kUsage =
    "check (--ies FILE | --ldt FILE | --results DIR) --standard STD --function F [--category C] [--color COLOUR] "
    "[--out DIR] [--mounting normal|low|high] [--outboard right|left] [--marked-d] [--confidence P]";

// The lamp variant options, shared by both ways of naming the regulation.
Status readVariant(const Args& a, Request& r) {
  const std::string mounting = a.get("--mounting", "normal");
  if (mounting == "low")
    r.mounting = Mounting::Low;
  else if (mounting == "high")
    r.mounting = Mounting::High;
  else if (mounting != "normal")
    return Error{"", 0, 0, "check: found --mounting " + mounting + ", expected normal, low or high"};
  const std::string outboard = a.get("--outboard", "right");
  if (outboard != "right" && outboard != "left")
    return Error{"", 0, 0, "check: found --outboard " + outboard + ", expected right or left"};
  r.outboardSign = outboard == "right" ? +1 : -1;
  r.markedD = a.has("--marked-d");
  return {};
}

struct CheckInput {
  Request request;
  std::optional<AngleConvention> csvConvention;  // from the scene's intensity detector
};

Result<CheckInput> inputFromOptions(const Args& a) {
  CheckInput in;
  in.request = {a.get("--standard"), a.get("--function"), a.get("--category"), a.get("--color")};
  if (in.request.standard.empty() || in.request.function.empty())
    return Error{"", 0, 0,
                 "check: found no --standard or --function, expected both (e.g. --standard UN-R148 --function stop "
                 "--category S1)"};
  LAMPYRIS_TRY(readVariant(a, in.request));
  return in;
}

// The scene's `regulation:` block, each key overridden by its explicit option.
// TODO(lead): the scene contract has no keys yet for the lamp variant (mounting, outboard side,
// marked D); they come from the options until it grows them.
Result<CheckInput> inputFromScene(const Args& a) {
  LAMPYRIS_ASSIGN_OR_RETURN(const Scene scene, loadScene(a.get("--scene")));
  if (!scene.regulation)
    return Error{a.get("--scene"), 0, 0, "found no `regulation:` block, expected one for check --scene"};
  const auto& block = *scene.regulation;
  auto pick = [&](const char* flag, const std::string& fromScene) { return a.has(flag) ? a.get(flag) : fromScene; };
  CheckInput in;
  in.request = {pick("--standard", block.standard), pick("--function", block.function),
                pick("--category", block.category), pick("--color", block.color)};
  LAMPYRIS_TRY(readVariant(a, in.request));
  if (scene.intensity) in.csvConvention = scene.intensity->grid.convention;
  return in;
}

Result<CheckOptions> optionsFrom(const Args& a) {
  CheckOptions o;
  if (a.has("--confidence")) {
    const auto c = parseDouble(a.get("--confidence"));
    if (!c || !(*c > 0 && *c < 1))
      return Error{"", 0, 0, "check: found --confidence " + a.get("--confidence") + ", expected a number in (0, 1)"};
    o.confidence = *c;
  }
  return o;
}

Result<AngleConvention> conventionFrom(const Args& a, AngleConvention fallback) {
  if (!a.has("--convention")) return fallback;
  const std::string c = a.get("--convention");
  if (c == "vertical_polar") return AngleConvention::VerticalPolar;
  if (c == "horizontal_polar") return AngleConvention::HorizontalPolar;
  return Error{"", 0, 0, "check: found --convention " + c + ", expected vertical_polar or horizontal_polar"};
}

std::string nowUtc() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// The chromaticity's standard error the run wrote in DIR/run.json (null: infinite, the run had
// one pass); 0 (none) when the file or the field is missing or unreadable (results from
// elsewhere, or from before it was written).
double runChromaticitySigma(const std::string& dir) {
  try {
    const YAML::Node sigma = YAML::LoadFile(dir + "/run.json")["intensity"]["chromaticity_sigma"];
    if (!sigma) return 0.0;
    if (sigma.IsNull()) return INFINITY;
    const double v = sigma.as<double>();
    return v > 0 ? v : 0.0;
  } catch (const YAML::Exception&) {
    return 0.0;
  }
}

// How the run in DIR estimated its noise (run.json intensity.noise_method); none when not said.
NoiseMethod runNoiseMethod(const std::string& dir) {
  try {
    const YAML::Node m = YAML::LoadFile(dir + "/run.json")["intensity"]["noise_method"];
    if (!m || !m.IsScalar()) return NoiseMethod::None;
    const std::string name = m.as<std::string>();
    if (name == "batches") return NoiseMethod::Batches;
    if (name == "pass_spread") return NoiseMethod::PassSpread;
  } catch (const YAML::Exception&) {
  }
  return NoiseMethod::None;
}

Result<IntensityGrid> measuredGrid(const Args& a, const Regulation& reg) {
  const bool ies = a.has("--ies");
  const std::string path = ies ? a.get("--ies") : a.get("--ldt");
  LAMPYRIS_ASSIGN_OR_RETURN(auto table, ies ? readIes(path) : readEulumdat(path));
  return gridFromTable(table, reg);
}

Status writeComparison(const Regulation& reg, const IntensityGrid& measured, const std::string& resultsDir,
                       const std::string& outDir, ReportContext& ctx) {
  LAMPYRIS_ASSIGN_OR_RETURN(const IntensityGrid simulated,
                            readIntensityCsv(resultsDir + "/intensity.csv", reg.convention));
  auto rows = comparePoints(reg, measured, simulated);
  if (!rows) return rows.error().withContext("comparing " + resultsDir + "/intensity.csv with the measurement");
  double worst = 0;
  for (const auto& r : *rows)
    if (std::isfinite(r.ratio)) worst = std::max(worst, std::abs(r.ratio - 1));
  LAMPYRIS_TRY(writeFileAtomically(outDir + "/comparison.csv", comparisonCsv(*rows)));
  char buf[160];
  std::snprintf(buf, sizeof buf, "%zu test points; largest |simulated/measured - 1| = %.4g (comparison.csv)",
                rows->size(), worst);
  ctx.info.emplace_back("simulation vs measurement", buf);
  std::printf("simulation vs measurement: %s\n", buf);
  return {};
}

int runCheck(const std::vector<std::string>& args) {
  const auto t0 = std::chrono::steady_clock::now();
  auto parsed = Args::parse(args,
                            {"--ies", "--ldt", "--results", "--scene", "--standard", "--function", "--category",
                             "--color", "--out", "--mounting", "--outboard", "--confidence", "--convention"},
                            {"--marked-d"});
  if (!parsed) return fail(parsed.error());
  const Args& a = *parsed;
  if (!a.positional().empty())
    return fail("check: found argument '" + a.positional()[0] + "', expected options only: lampyris " + kUsage);
  const bool measured = a.has("--ies") || a.has("--ldt");
  if (a.has("--ies") && a.has("--ldt")) return fail("check: found both --ies and --ldt, expected one measured file");
  if (!measured && !a.has("--results"))
    return fail(std::string("check: found no input, expected --ies, --ldt or --results: lampyris ") + kUsage);
  auto input = a.has("--scene") ? inputFromScene(a) : inputFromOptions(a);
  if (!input) return fail(input.error());
  const Request* request = &input->request;
  auto options = optionsFrom(a);
  if (!options) return fail(options.error());
  auto reg = loadRegulation(*request, defaultRegulationsDir());
  if (!reg) return fail(reg.error());
  const std::string outDir = a.get("--out", measured ? "" : a.get("--results"));
  if (outDir.empty()) return fail("check: found no --out, expected the directory for report.json and report.html");
  std::error_code ec;
  fs::create_directories(outDir, ec);
  if (ec)
    return fail(outDir + ": found a directory that cannot be created (" + ec.message() +
                "), expected a writable --out");

  ReportContext ctx;
  ctx.info = {{"command", "lampyris check"},
              {"lampyris_version", kLampyrisVersion},
              {"checked_at", nowUtc()},
              {"regulations_dir", defaultRegulationsDir()}};
  IntensityGrid grid;
  if (measured) {
    auto g = measuredGrid(a, *reg);
    if (!g) return fail(g.error());
    grid = std::move(*g);
    ctx.info.emplace_back("measured_file", a.has("--ies") ? a.get("--ies") : a.get("--ldt"));
    ctx.info.emplace_back(
        "measurement",
        "sampled at the regulation's directions; rel_noise 0 (measurement uncertainty not modelled); no colour");
    if (auto s = writeFileAtomically(outDir + "/measured_intensity.csv", intensityCsv(grid)); !s)
      return fail(s.error());
    if (a.has("--results"))
      if (auto s = writeComparison(*reg, grid, a.get("--results"), outDir, ctx); !s) return fail(s.error());
  } else {
    auto convention = conventionFrom(a, input->csvConvention.value_or(reg->convention));
    if (!convention) return fail(convention.error());
    auto g = readIntensityCsv(a.get("--results") + "/intensity.csv", *convention);
    if (!g) return fail(g.error());
    grid = std::move(*g);
    ctx.info.emplace_back("results", a.get("--results") + "/intensity.csv");
    grid.chromaticitySigma = runChromaticitySigma(a.get("--results"));
    grid.noiseMethod = runNoiseMethod(a.get("--results"));
    ctx.images = reportImagesOfResults(a.get("--results"));
    if (grid.chromaticitySigma == 0)
      ctx.info.emplace_back("colour noise",
                            "unknown (no intensity.chromaticity_sigma in run.json): colour judged without uncertainty");
  }
  auto verdicts = check(*reg, grid, *options);
  if (!verdicts) return fail(verdicts.error());
  char secs[32];
  std::snprintf(secs, sizeof secs, "%.3f",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  ctx.info.emplace_back("check_seconds", secs);
  if (auto s = writeReports(outDir, *verdicts, grid, ctx); !s) return fail(s.error());
  std::fputs(verdicts->toString().c_str(), stdout);
  return verdicts->verdict == Verdict::Pass ? kExitOk : kExitCheckFailed;
}

const CommandRegistration kCheck{
    {"check", std::string(kUsage) + "   check a measured file or finished results against a regulation", runCheck}};

}  // namespace

}  // namespace lampyris::app
