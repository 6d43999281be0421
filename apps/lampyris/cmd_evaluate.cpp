// lampyris evaluate SCENE --out DIR [run options]: run, then check against the scene's
// regulation, then write report.json and report.html. Tracing may stop early, as soon as every
// verdict is decided at the stated confidence. Exit 0 pass, 1 fail or undecided, 2 error, 130
// interrupted (no report then).
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "command.h"
#include "lampyris/regulation/checker.h"
#include "lampyris/regulation/governing.h"
#include "lampyris/regulation/lamp.h"
#include "lampyris/regulation/report.h"
#include "lampyris/run/lamp_check.h"
#include "lampyris/run/run_pipeline.h"
#include "lampyris/run/scene_regulation.h"

namespace lampyris::app {

namespace {

using namespace lampyris::regulation;

using Clock = std::chrono::steady_clock;

// "(smallest margin … at …; 4 passes, 1.8 s far field, 25.3 s in all, stopped by …)".
std::string summaryTail(const std::optional<Governing>& g, const ProgressiveSummary& s, Clock::time_point start) {
  char text[160];
  std::snprintf(text, sizeof text, "; %ld passes, %.1f s far field, %.1f s in all, stopped by %s)", s.passes, s.seconds,
                std::chrono::duration<double>(Clock::now() - start).count(), toString(s.reason).c_str());
  return " (" + marginText(g) + text;
}

// One line per function and per ratio: its verdict and what governs it.
void printLamp(const LampVerdicts& lamp) {
  for (const FunctionVerdicts& f : lamp.functions) {
    std::printf("  %s (%s): %s\n", f.name.c_str(), f.verdicts.regulation.title().c_str(), toString(f.verdict).c_str());
    if (f.verdict != Verdict::Pass) {
      std::printf("%s", f.verdicts.toString().c_str());
      for (const auto& [lampName, v] : f.failedLamps)
        if (v.verdict != Verdict::Pass) std::printf("    with '%s' failed: %s", lampName.c_str(), v.toString().c_str());
    }
  }
  for (const RatioResult& r : lamp.ratios) std::printf("  %s\n", r.toString().c_str());
}

// A `functions:` scene: one trace, every function and ratio judged, one report.
int evaluateLamp(RunOptions options, Scene scene, Clock::time_point start) {
  auto regs = lampRegulationsOf(scene);
  if (!regs) return fail(regs.error());
  options.functionsStopRule = makeLampStopRule(*regs);
  auto outcome = runScene(options, std::move(scene));
  if (!outcome) return fail(outcome.error());
  if (outcome->interrupted()) return reportInterrupted(*outcome);
  auto lamp = checkLamp(*regs, *outcome->functions);
  if (!lamp) return fail(lamp.error());
  const ProgressiveSummary& s = outcome->summary;
  const ReportContext ctx = reportContextOf(*outcome, options.scenePath);
  if (outcome->writesOutputs)
    if (Status w = writeLampReports(options.outDir, *lamp, outcome->functionGrids, ctx); !w) return fail(w.error());
  std::printf("%s: %s, %zu functions and %zu ratios%s\n", ctx.title.c_str(), toString(lamp->verdict).c_str(),
              lamp->functions.size(), lamp->ratios.size(), summaryTail(governing(*lamp), s, start).c_str());
  printLamp(*lamp);
  return lamp->verdict == Verdict::Pass ? kExitOk : kExitCheckFailed;
}

int evaluateCommand(const std::vector<std::string>& args) {
  const Clock::time_point start = Clock::now();
  auto options = parseRunOptions(args);
  if (!options) return fail(options.error());
  auto scene = loadScene(options->scenePath);
  if (!scene) return fail(scene.error());
  if (!scene->functions.empty()) return evaluateLamp(std::move(*options), std::move(*scene), start);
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
  std::printf("%s: %s%s\n", ctx.title.c_str(), toString(verdicts->verdict).c_str(),
              summaryTail(governing(*verdicts), s, start).c_str());
  if (verdicts->verdict != Verdict::Pass) std::printf("%s", verdicts->toString().c_str());
  return verdicts->verdict == Verdict::Pass ? kExitOk : kExitCheckFailed;
}

const CommandRegistration registration{
    {"evaluate", "evaluate SCENE --out DIR [run options]   run, check the regulation, write report.html/json",
     evaluateCommand}};

}  // namespace

}  // namespace lampyris::app
