// lampyris evaluate SCENE --out DIR [run options]: run, then check against the scene's
// regulation, then write report.json and report.html. Tracing may stop early, as soon as every
// verdict is decided at the stated confidence. Exit 0 pass, 1 fail or undecided, 2 error, 130
// interrupted (no report then).
#include <cstdio>
#include <filesystem>

#include "command.h"
#include "lampyris/regulation/checker.h"
#include "lampyris/regulation/report.h"
#include "lampyris/run/run_pipeline.h"
#include "lampyris/run/scene_regulation.h"

namespace lampyris::app {

namespace {

using namespace lampyris::regulation;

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
  const ReportContext ctx = reportContextOf(*outcome, options->scenePath);
  if (outcome->writesOutputs)  // rank 0 only under mpirun
    if (Status w = writeReports(options->outDir, *verdicts, *outcome->intensity, ctx); !w) return fail(w.error());
  std::printf("%s: %s (%ld passes, %.1f s, stopped by %s)\n", ctx.title.c_str(), toString(verdicts->verdict).c_str(),
              s.passes, s.seconds, toString(s.reason).c_str());
  if (verdicts->verdict != Verdict::Pass) std::printf("%s", verdicts->toString().c_str());
  return verdicts->verdict == Verdict::Pass ? kExitOk : kExitCheckFailed;
}

const CommandRegistration registration{
    {"evaluate", "evaluate SCENE --out DIR [run options]   run, check the regulation, write report.html/json",
     evaluateCommand}};

}  // namespace

}  // namespace lampyris::app
