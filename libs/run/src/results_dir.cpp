// An `evaluate` output folder read back (results_dir.h).
#include "lampyris/run/results_dir.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

namespace lampyris {

namespace {

// A JSON file (a YAML subset) with parse errors at their line.
Result<YAML::Node> loadJson(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    return makeError(path, 0,
                     "found no such file, expected the output of `lampyris evaluate` (report.json, "
                     "intensity.csv and run.json)");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return makeError(path, e.mark.line + 1, "found text that is not JSON (" + e.msg + "), expected a JSON object");
  }
}

std::string scalarOr(const YAML::Node& n, const std::string& fallback) {
  return n && n.IsScalar() ? n.as<std::string>() : fallback;
}

Result<regulation::Request> requestOf(const YAML::Node& report, const std::string& path) {
  if (report["functions"])
    return makeError(path, 1,
                     "found a lamp report of " + std::to_string(report["functions"].size()) +
                         " functions, expected the report of one regulation");
  const YAML::Node reg = report["regulation"];
  if (!reg || !reg.IsMap() || !reg["standard"] || !reg["function"])
    return makeError(path, reg ? reg.Mark().line + 1 : 1,
                     "found no regulation {standard, function}, expected the report.json of `lampyris evaluate`");
  regulation::Request r;
  r.standard = scalarOr(reg["standard"], "");
  r.function = scalarOr(reg["function"], "");
  r.category = scalarOr(reg["category"], "");
  r.color = scalarOr(reg["color"], "");
  return r;
}

// run.json's intensity block: the convention, the chromaticity's standard error (null:
// infinite, one pass; missing: 0, none) and the noise method.
Status applyRunJson(const YAML::Node& run, const std::string& path, AngleConvention& convention, IntensityGrid* g) {
  const YAML::Node in = run["intensity"];
  if (!in || !in.IsMap()) return makeError(path, 1, "found no intensity block, expected a run with a far field");
  const std::string c = scalarOr(in["convention"], "vertical_polar");
  if (c != "vertical_polar" && c != "horizontal_polar")
    return makeError(path, in["convention"].Mark().line + 1,
                     "found convention '" + c + "', expected vertical_polar or horizontal_polar");
  convention = c == "vertical_polar" ? AngleConvention::VerticalPolar : AngleConvention::HorizontalPolar;
  if (!g) return {};
  try {
    const YAML::Node sigma = in["chromaticity_sigma"];
    g->chromaticitySigma = !sigma ? 0.0 : sigma.IsNull() ? double(INFINITY) : std::max(0.0, sigma.as<double>());
  } catch (const YAML::Exception& e) {
    return makeError(path, e.mark.line + 1, "found chromaticity_sigma that is not a number, expected one");
  }
  const std::string method = scalarOr(in["noise_method"], "none");
  g->noiseMethod = method == "batches"       ? NoiseMethod::Batches
                   : method == "pass_spread" ? NoiseMethod::PassSpread
                                             : NoiseMethod::None;
  return {};
}

}  // namespace

Result<EvaluatedResults> readEvaluatedResults(const std::string& dir) {
  const std::string reportPath = dir + "/report.json", runPath = dir + "/run.json";
  LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node report, loadJson(reportPath));
  LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node run, loadJson(runPath));
  EvaluatedResults r;
  LAMPYRIS_ASSIGN_OR_RETURN(r.request, requestOf(report, reportPath));
  r.reportVerdict = scalarOr(report["verdict"], "");
  AngleConvention convention = AngleConvention::VerticalPolar;
  LAMPYRIS_TRY(applyRunJson(run, runPath, convention, nullptr));
  LAMPYRIS_ASSIGN_OR_RETURN(r.grid, readIntensityCsv(dir + "/intensity.csv", convention));
  LAMPYRIS_TRY(applyRunJson(run, runPath, convention, &r.grid));
  return r;
}

}  // namespace lampyris
