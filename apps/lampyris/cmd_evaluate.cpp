// lampyris evaluate SCENE --out DIR [run options]: run, then check against the scene's
// regulation, then write report.json and report.html. Tracing may stop early, as soon as every
// verdict is decided at the stated confidence. Exit 0 pass, 1 fail or undecided, 2 error, 130
// interrupted (no report then).
#include <cstdio>
#include <filesystem>

#include "command.h"
#include "lampyris/regulation/checker.h"
#include "lampyris/regulation/report.h"
#include "run_pipeline.h"
#include "version.h"

namespace lampyris::app {

namespace {

using namespace lampyris::regulation;

Result<Regulation> regulationOf(const Scene& scene) {
  if (!scene.regulation) return Error{scene.path, 0, 0, "found no `regulation:` block, expected one for evaluate (or use run)"};
  const RegulationRequest& b = *scene.regulation;
  Request r{b.standard, b.function, b.category, b.color};
  r.mounting = b.mounting == "low" ? Mounting::Low : b.mounting == "high" ? Mounting::High : Mounting::Normal;
  r.outboardSign = b.outboard == "left" ? -1 : +1;
  r.markedD = b.markedD;
  auto reg = loadRegulation(r, defaultRegulationsDir());
  if (!reg) return reg.error().withContext(scene.path + ": regulation");
  return reg;
}

// The grid must have a bin centred on every test point: the checker reads bins, it does not
// interpolate a coarse grid.
Status gridCoversRegulation(const Scene& scene, const Regulation& reg) {
  if (!scene.intensity) return Error{scene.path, 0, 0, "found no intensity detector, expected one for evaluate"};
  const RequiredGrid need = requiredGrid(reg);
  for (const HV& at : need.directions) {
    int ih = 0, iv = 0;
    if (!binCentredOn(scene.intensity->grid, at, ih, iv))
      return Error{scene.path, 0, 0, "the intensity grid (h_deg " + scene.intensity->grid.h.toString() + ", v_deg " +
                                         scene.intensity->grid.v.toString() + ") has no bin centred on test point " + pointName(at) +
                                         ", expected a grid through every test point, e.g. h_deg " + need.h.toString() + ", v_deg " + need.v.toString()};
  }
  return {};
}

int evaluateCommand(const std::vector<std::string>& args) {
  auto options = parseRunOptions(args);
  if (!options) return fail(options.error());
  auto scene = loadScene(options->scenePath);
  if (!scene) return fail(scene.error());
  auto reg = regulationOf(*scene);
  if (!reg) return fail(reg.error());
  if (Status s = gridCoversRegulation(*scene, *reg); !s) return fail(s.error());
  options->stopRule = makeStopRule(*reg);
  auto outcome = runScene(*options, std::move(*scene));
  if (!outcome) return fail(outcome.error());
  // No verdict on an unfinished run: --resume finishes it and writes the report.
  if (outcome->interrupted()) return reportInterrupted(*outcome);
  auto verdicts = check(*reg, *outcome->intensity);
  if (!verdicts) return fail(verdicts.error());

  const ProgressiveSummary& s = outcome->summary;
  ReportContext ctx;
  ctx.title = std::filesystem::path(options->scenePath).filename().string();
  ctx.runPlan = describe(outcome->plan);
  ctx.info = {{"scene", options->scenePath},
              {"passes", std::to_string(s.passes)},
              {"photons", std::to_string(s.photons)},
              {"noise reached (brightest 10% of bins)", std::to_string(s.noise)},
              {"stopped by", toString(s.reason)},
              {"seconds", std::to_string(s.seconds)},
              {"estimated seconds to the noise target", std::to_string(s.secondsToTarget)},
              {"lampyris", kLampyrisVersion}};
  if (outcome->writesOutputs)  // rank 0 only under mpirun
    if (Status w = writeReports(options->outDir, *verdicts, *outcome->intensity, ctx); !w) return fail(w.error());
  std::printf("%s: %s (%ld passes, %.1f s, stopped by %s)\n", ctx.title.c_str(), toString(verdicts->verdict).c_str(), s.passes,
              s.seconds, toString(s.reason).c_str());
  if (verdicts->verdict != Verdict::Pass) std::printf("%s", verdicts->toString().c_str());
  return verdicts->verdict == Verdict::Pass ? kExitOk : kExitCheckFailed;
}

const CommandRegistration registration{{"evaluate", "evaluate SCENE --out DIR [run options]   run, check the regulation, write report.html/json", evaluateCommand}};

}  // namespace

}  // namespace lampyris::app
