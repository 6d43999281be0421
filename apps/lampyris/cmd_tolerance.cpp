// lampyris tolerance SCENE --out DIR [--min-yield Y] [run options]: the far field traced once
// with every source apart, the scene's `tolerances:` samples recombined and checked against its
// regulation, tolerance.json written. Exit 0 when the yield's 95 % lower bound is at least
// --min-yield (default 0.99), 1 otherwise, 2 on bad input.
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "command.h"
#include "lampyris/core/text.h"
#include "lampyris/trace/embree_scene.h"
#include "mpi_world.h"
#include "run_pipeline.h"
#include "scene_regulation.h"
#include "tolerance_study.h"

namespace lampyris::app {

namespace {

// --min-yield Y taken out of `args` (the rest are run options).
Result<double> takeMinYield(std::vector<std::string>& args) {
  double minYield = 0.99;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] != "--min-yield") continue;
    const std::string text = i + 1 < args.size() ? args[i + 1] : "";
    auto v = parseDouble(text);
    if (!v || !(*v >= 0 && *v <= 1))
      return Error{"", 0, 0, "option --min-yield: found '" + text + "', expected a number in [0, 1]"};
    minYield = *v;
    args.erase(args.begin() + long(i), args.begin() + long(i) + 2);
    break;
  }
  return minYield;
}

// The far field with every source apart, by the scene's trace settings and the run options.
Result<ProgressiveSummary> traceSources(const Scene& scene, const RunOptions& o, SourceFarFieldAccumulator& acc) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto embree, EmbreeScene::build(scene));
  const FarFieldAccumulator binning(*scene.intensity);
  ForwardTracer tracer(scene, *embree, binning);
  const TraceSettings& t = scene.trace;
  DriverOptions d;
  d.minPasses = t.minPasses;
  d.maxPasses = t.maxPasses;
  d.targetNoise = o.targetNoise.value_or(t.targetNoise);
  d.maxSeconds = o.maxSeconds.value_or(t.maxSeconds);
  LAMPYRIS_TRY(d.validate());
  return runSourceFarField(tracer, acc, o.seed.value_or(t.seed), t.photonsPerPass, d);
}

int toleranceCommand(const std::vector<std::string>& argsIn) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> args = argsIn;
  auto minYield = takeMinYield(args);
  if (!minYield) return fail(minYield.error());
  auto options = parseRunOptions(args);
  if (!options) return fail(options.error());
  if (options->resume) return fail("option --resume: tolerance has no checkpoint to resume from");
  if (MpiWorld::instance().size() > 1)
    return fail("tolerance runs on one process: found " + std::to_string(MpiWorld::instance().size()) +
                " MPI ranks, expected 1 (run it without mpirun)");
  auto scene = loadScene(options->scenePath);
  if (!scene) return fail(scene.error());
  if (!scene->tolerances)
    return fail(Error{scene->path, 0, 0, "found no `tolerances:` block, expected one for tolerance"});
  auto reg = regulationOf(*scene);
  if (!reg) return fail(reg.error());
  if (Status s = gridCoversRegulation(*scene, *reg); !s) return fail(s.error());

  const int threads = options->threads.value_or(tbb::info::default_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  SourceFarFieldAccumulator far(*scene->intensity, scene->sources.size());
  auto run = traceSources(*scene, *options, far);
  if (!run) return fail(run.error());
  auto summary = studyTolerances(*scene, far, *reg);
  if (!summary) return fail(summary.error());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::error_code ec;
  std::filesystem::create_directories(options->outDir, ec);
  if (ec) return fail(Error{options->outDir, 0, 0, "cannot create the output folder: " + ec.message()});
  const std::string json = toleranceJson(*summary, options->scenePath, *run, seconds);
  if (Status w = writeFileAtomically((std::filesystem::path(options->outDir) / "tolerance.json").string(), json); !w)
    return fail(w.error());
  const ToleranceSummary& s = *summary;
  std::printf("%s: yield %.4f (95 %% interval %.4f … %.4f) over %ld samples: %ld pass, %ld fail, %ld undecided%s%s\n",
              std::filesystem::path(options->scenePath).filename().string().c_str(), s.yield(), s.yieldLo, s.yieldHi,
              s.samples, s.passed, s.failed, s.undecided,
              s.firstToFail.empty() ? "" : "; first to fail: ", s.firstToFail.c_str());
  std::printf("far field: %ld passes, %.4g photons, noise %.3g%%, %.1f s; total %.1f s\n", run->passes,
              double(run->photons), run->noise * 100, run->seconds, seconds);
  return s.yieldLo >= *minYield ? kExitOk : kExitCheckFailed;
}

const CommandRegistration registration{
    {"tolerance",
     "tolerance SCENE --out DIR [--min-yield Y] [run options]   yield of the scene's tolerances against its regulation",
     toleranceCommand}};

}  // namespace

}  // namespace lampyris::app
