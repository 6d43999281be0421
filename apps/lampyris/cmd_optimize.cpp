// `lampyris optimize SCENE --out DIR [run options]` (DESIGN.md §8): the scene's `optimize:` block
// searched with NLopt, every design traced with the same seed; optimize.json after every
// evaluation, then best.yaml, the best design's files and report.html. Exit 0 when the best
// design passes its regulation (or, without one, when a best design was found), 1 when none
// does, 2 on bad input, 130 when interrupted (`--resume` continues from optimize.json).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "command.h"
#include "lampyris/core/text.h"
#include "lampyris/run/optimize_output.h"
#include "lampyris/run/stop_signals.h"

namespace lampyris::app {

namespace {

bool onTerminal() { return ::isatty(2) && std::getenv("CI") == nullptr; }

// "evaluation 3/40: 190.2 ± 0.8 lm, pass (1.2 s)" on stderr, on a terminal only.
void progressLine(const OptimizeEvaluation& e, long index, const OptimizeSpec& spec) {
  if (!onTerminal()) return;
  const DesignScore& d = e.score;
  std::fprintf(stderr, "evaluation %ld/%d%s: objective %s ± %s (%s), %s, %.1f s%s\n", index + 1, spec.evaluations,
               e.retrace ? " (traced again)" : "", toShortString(d.objective).c_str(), toShortString(d.sigma).c_str(),
               toString(spec.goal).c_str(), regulation::toString(d.verdict).c_str(), d.seconds,
               d.failure.empty() ? "" : (": " + d.failure).c_str());
}

int optimizeCommand(const std::vector<std::string>& args) {
  auto run = parseRunOptions(args);
  if (!run) return fail(run.error());
  const StopSignalsCaught signals(true);
  OptimizeOptions options;
  options.run = *run;
  options.run.interrupted = [] { return stopSignalSeen(); };
  options.progress = [&](const OptimizeOutcome& soFar) {
    progressLine(soFar.evaluations.back(), long(soFar.evaluations.size()) - 1, soFar.spec);
    if (Status s = writeOptimizeProgress(run->outDir, soFar, soFar.spec, run->scenePath); !s)
      std::fprintf(stderr, "lampyris: %s\n", s.error().toString().c_str());
  };
  auto outcome = optimizeScene(options);
  if (!outcome) return fail(outcome.error());
  const OptimizeSpec& spec = outcome->spec;
  if (outcome->stoppedBy == "interrupted") {
    if (Status s = writeOptimizeProgress(run->outDir, *outcome, spec, run->scenePath); !s) return fail(s.error());
    std::fprintf(stderr, "lampyris: interrupted after %zu evaluations; optimize.json written; continue with --resume\n",
                 outcome->evaluations.size());
    return kExitInterrupted;
  }
  if (Status s = writeOptimizeFiles(run->outDir, *outcome, spec, *run); !s) return fail(s.error());
  const DesignScore& best = outcome->bestFinal;
  std::printf("%s: best %s %s ± %s after %zu evaluations (%s), %s; %s\n", run->scenePath.c_str(),
              toString(spec.goal).c_str(), toShortString(best.objective).c_str(), toShortString(best.sigma).c_str(),
              outcome->evaluations.size(), outcome->stoppedBy.c_str(), regulation::toString(best.verdict).c_str(),
              regulation::marginText(best.governing).c_str());
  if (outcome->best < 0) return kExitCheckFailed;
  return !outcome->judged || best.verdict == regulation::Verdict::Pass ? kExitOk : kExitCheckFailed;
}

const CommandRegistration registration{
    {"optimize", "optimize SCENE --out DIR [run options]   search the optimize: block's parameters with NLopt",
     optimizeCommand}};

}  // namespace

}  // namespace lampyris::app
