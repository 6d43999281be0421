// `lampyris fit TABLE --model lambert+abg|lambert+ggx|ggx|abg --out FILE.fit.yaml [--max-iterations N]`:
// fits a measured BSDF table with Ceres and writes the .fit.yaml (docs/scene-file.md, "Output
// files") and, beside it, FILE.fit.svg (measured against fitted in the plane of incidence). Both
// are written whole, and only once the fit has run. Warnings (energy excess, a poor fit, a fit
// that did not converge) go to stderr. A fit whose kept start did not converge is a check that
// fails: its files are written (for inspection, termination recorded) and the exit code is 1.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "command.h"
#include "lampyris/bsdf/fit.h"
#include "lampyris/bsdf/measured.h"
#include "lampyris/core/text.h"

namespace lampyris::app {

namespace {

std::string plotPathFor(const std::string& out) {
  const std::string suffix = ".fit.yaml";
  if (out.size() > suffix.size() && out.compare(out.size() - suffix.size(), suffix.size(), suffix) == 0)
    return out.substr(0, out.size() - suffix.size()) + ".fit.svg";
  return out + ".svg";
}

int runFit(const std::vector<std::string>& args) {
  auto parsed = Args::parse(args, {"--model", "--out", "--max-iterations"}, {});
  if (!parsed) return fail(parsed.error());
  if (parsed->positional().size() != 1)
    return fail("fit: found " + std::to_string(parsed->positional().size()) +
                " table arguments, expected one: lampyris fit TABLE --model MODEL --out FILE.fit.yaml");
  if (!parsed->has("--out")) return fail("fit: found no --out, expected --out FILE.fit.yaml");
  auto model = parseFitModel(parsed->get("--model", "lambert+abg"));
  if (!model) return fail("fit: --model: " + model.error().message);
  FitOptions options;
  if (parsed->has("--max-iterations")) {
    const auto n = parseInt(parsed->get("--max-iterations"));
    if (!n || *n < 1 || *n > 1000000)
      return fail("fit: option --max-iterations: found '" + parsed->get("--max-iterations") +
                  "', expected a whole number 1 … 1000000");
    options.maxIterations = int(*n);
  }
  // The folder of --out first, so that a fit is never computed only to fail on writing it.
  const std::filesystem::path folder = std::filesystem::path(parsed->get("--out")).parent_path();
  std::error_code ec;
  if (!folder.empty()) std::filesystem::create_directories(folder, ec);
  if (ec) return fail("fit: --out: cannot create the folder '" + folder.string() + "': " + ec.message());
  auto table = readMeasuredTable(parsed->positional()[0]);
  if (!table) return fail(table.error());
  for (const auto& w : table->warnings) std::fprintf(stderr, "lampyris: warning: %s\n", w.c_str());
  auto fit = fitMeasuredTable(*table, *model, options);
  if (!fit) return fail(fit.error());
  for (const auto& w : fit->warnings) std::fprintf(stderr, "lampyris: warning: %s\n", w.c_str());
  const std::string out = parsed->get("--out");
  const std::string plot = plotPathFor(out);
  if (auto s = writeFileAtomically(out, fitToYaml(*fit)); !s) return fail(s.error());
  if (auto s = writeFileAtomically(plot, fitPlotSvg(*table, *fit)); !s) return fail(s.error());
  std::printf("%s: %s, rms_log %.4f, rms_rel %.4f over %d values; wrote %s and %s\n", table->file.c_str(),
              fitModelName(fit->model).c_str(), fit->rmsLog, fit->rmsRel, fit->points, out.c_str(), plot.c_str());
  // The warning naming the termination and Ceres' message is among fit->warnings above.
  return fit->converged() ? kExitOk : kExitCheckFailed;
}

const CommandRegistration kFit{
    {"fit",
     "fit TABLE --model lambert+abg|lambert+ggx|ggx|abg --out FILE.fit.yaml [--max-iterations N]   measured BSDF → "
     "fitted model",
     runFit}};

}  // namespace

}  // namespace lampyris::app
