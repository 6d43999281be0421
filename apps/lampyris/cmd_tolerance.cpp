// lampyris tolerance SCENE --out DIR [--min-yield Y] [run options]: the far field traced once
// with every source apart (to the scene's noise target), each of the scene's `tolerances:`
// samples recombined from it, or, when a sample moves sources or parts or changes materials,
// re-traced with the nominal run's photons (tolerance_retrace.h), checked against the
// regulation; tolerance.json, tolerance_samples.csv and report.json/report.html (the nominal
// lamp and the tolerance section) written. Exit 0 when the yield's 95 % lower bound is at least
// --min-yield (default 0.99), 1 otherwise, 2 on bad input. Under mpirun the ranks share the
// nominal run's passes and then the samples (tolerance_study.h); rank 0 writes and prints.
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "command.h"
#include "lampyris/core/text.h"
#include "lampyris/regulation/lamp.h"
#include "lampyris/regulation/report.h"
#include "lampyris/run/lamp_check.h"
#include "lampyris/run/mpi_world.h"
#include "lampyris/run/run_pipeline.h"
#include "lampyris/run/scene_regulation.h"
#include "lampyris/run/stage_runner.h"
#include "lampyris/run/stop_signals.h"
#include "lampyris/run/tolerance_output.h"
#include "lampyris/run/tolerance_retrace.h"
#include "lampyris/run/tolerance_study.h"
#include "lampyris/run/version.h"
#include "lampyris/trace/path/embree_scene.h"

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

// The far field with every source apart, by the scene's trace settings and the run options,
// shared out over the MPI ranks; a stop request ends it after its current round.
Result<ProgressiveSummary> traceSources(const Scene& scene, const RunOptions& o, SourceFarFieldAccumulator& acc,
                                        const std::function<bool()>& stopRequested) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto embree, EmbreeScene::build(scene));
  const FarFieldAccumulator binning(*scene.intensity);
  ForwardTracer tracer(scene, *embree, binning);
  tracer.keepPerSource(true);
  const TraceSettings& t = scene.trace;
  SourceFarFieldEstimate estimate(tracer, acc, o.seed.value_or(t.seed), t.photonsPerPass);
  const StageOptions options{
      {t.minPasses, t.maxPasses, o.targetNoise.value_or(t.targetNoise), o.maxSeconds.value_or(t.maxSeconds)}, {}};
  StageContext context;
  context.world = &MpiWorld::instance();
  context.interrupted = stopRequested;
  LAMPYRIS_ASSIGN_OR_RETURN(const DriverSummary s, runStage(estimate, {}, options, context));
  return ProgressiveSummary{s.passes, s.photons, s.noise, s.seconds, s.reason, estimate.energy(), s.secondsToTarget};
}

// A SIGINT/SIGTERM stopped the study (rank 0's decides, so all ranks agree): rank 0 says where;
// nothing is written (tolerance keeps no checkpoint). Returns 130 as run does.
int reportInterrupted(const std::string& where) {
  if (MpiWorld::instance().isRoot())
    std::fprintf(stderr, "lampyris: interrupted in %s; nothing written (tolerance has no checkpoint to resume from)\n",
                 where.c_str());
  return kExitInterrupted;
}

// The samples' study: every sample recombined from `far`, or re-traced when the tolerances move
// anything (the scene is moved per sample and put back).
// With `fluxFactors`, of one lamp function (its sources scaled by them).
Result<ToleranceSummary> study(Scene& scene, const regulation::Regulation& reg, const SourceFarFieldAccumulator& far,
                               const SampleTraceBudget& budget, ToleranceRunInfo& info,
                               const std::vector<double>* fluxFactors = nullptr) {
  const MpiWorld& world = MpiWorld::instance();
  SampleSplit split{world.rank(), world.size(), [&](const std::vector<double>& v) { return world.allGather(v); }};
  if (!scene.tolerances->retraces()) return studyTolerances(scene, far, reg, split, fluxFactors);
  LAMPYRIS_ASSIGN_OR_RETURN(const regulation::Verdicts nominal,
                            regulation::check(reg, far.combine(functionScales(far.sources(), fluxFactors))));
  SampleRetracer retracer(scene, budget);
  auto s = studyTolerances(
      scene, reg, [&](Rng& rng, std::vector<double>& values) { return retracer.trace(rng, values); },
      retracedVariables(*scene.tolerances), nominal, split, fluxFactors);
  // Every rank's share of the re-tracing: samples summed, the slowest rank's seconds.
  for (const auto& r : world.allGather({double(retracer.samplesTraced()), retracer.seconds()})) {
    info.retracedSamples += long(r[0]);
    info.retraceSeconds = std::max(info.retraceSeconds, r[1]);
  }
  info.passesPerSample = budget.passes;
  info.photonsPerPass = budget.photonsPerPass;
  return s;
}

// What the samples are judged against: the scene's regulation, or each of its functions' (the
// function's name and flux factors).
struct Judged {
  std::string name;
  regulation::Regulation reg;
  const std::vector<double>* fluxFactors = nullptr;
};

Result<std::vector<Judged>> judgedOf(const Scene& scene) {
  std::vector<Judged> out;
  if (scene.functions.empty()) {
    LAMPYRIS_ASSIGN_OR_RETURN(regulation::Regulation reg, regulationOf(scene));
    LAMPYRIS_TRY(gridCoversRegulation(scene, reg));
    out.push_back({"", std::move(reg), nullptr});
    return out;
  }
  LAMPYRIS_ASSIGN_OR_RETURN(LampRegulations regs, lampRegulationsOf(scene));
  for (size_t f = 0; f < regs.functions.size(); ++f)
    out.push_back({regs.functions[f].name, std::move(regs.functions[f].regulation), &scene.functions[f].fluxFactors});
  return out;
}

// The lamp's tolerance section: its yield, a row per function, each function's first histogram.
regulation::ReportContext::ToleranceStudy lampToleranceReport(const ToleranceSummary& lamp,
                                                              const std::vector<FunctionTolerance>& studies,
                                                              const ToleranceRunInfo& info) {
  regulation::ReportContext::ToleranceStudy t = toleranceReport(lamp, info);
  t.summary = "Lamp (every function passes): " + t.summary;
  t.header = {"function", "yield", "95 % interval", "pass", "fail", "undecided", "first to fail"};
  t.rows.clear();
  t.histograms.clear();
  for (const FunctionTolerance& f : studies) {
    const ToleranceSummary& s = f.summary;
    t.rows.push_back({f.name, toShortString(s.yield()), toShortString(s.yieldLo) + " … " + toShortString(s.yieldHi),
                      std::to_string(s.passed), std::to_string(s.failed), std::to_string(s.undecided),
                      s.firstToFail.empty() ? "–" : s.firstToFail});
    auto own = toleranceReport(s, info);
    if (own.histograms.empty()) continue;
    own.histograms[0].title = f.name + " " + own.histograms[0].title;
    t.histograms.push_back(own.histograms[0]);
  }
  return t;
}

// report.json and report.html: the nominal lamp's check with the tolerance section; for a
// `functions:` scene, every function's (the ratios are not judged over the samples).
Status writeToleranceReports(const std::string& dir, const std::string& scenePath, const ToleranceSummary& s,
                             const std::vector<Judged>& judged, const std::vector<FunctionTolerance>& studies,
                             const ToleranceRunInfo& info, const SourceFarFieldAccumulator& far) {
  regulation::ReportContext ctx;
  ctx.title = std::filesystem::path(scenePath).filename().string() + " (nominal) and its tolerances";
  ctx.info = {{"scene", scenePath},
              {"nominal passes", std::to_string(info.nominal.passes)},
              {"nominal photons", std::to_string(info.nominal.photons)},
              {"noise reached (brightest 10% of bins)", std::to_string(info.nominal.noise)},
              {"seconds", std::to_string(info.seconds)},
              {"CPU seconds", std::to_string(info.cpuSeconds)},
              {"lampyris", kLampyrisVersion}};
  std::vector<IntensityGrid> grids;
  std::vector<regulation::FunctionVerdicts> functions;
  for (const Judged& j : judged) {
    grids.push_back(far.combine(functionScales(far.sources(), j.fluxFactors)));
    LAMPYRIS_ASSIGN_OR_RETURN(regulation::Verdicts v, regulation::check(j.reg, grids.back()));
    functions.push_back({j.name, std::move(v), {}, {}, regulation::Verdict::Undecided});
  }
  if (judged.size() == 1 && judged[0].name.empty()) {
    ctx.tolerance = toleranceReport(s, info);
    return regulation::writeReports(dir, functions[0].verdicts, grids[0], ctx);
  }
  ctx.tolerance = lampToleranceReport(s, studies, info);
  return regulation::writeLampReports(dir, regulation::combineLamp(std::move(functions), {}), grids, ctx);
}

// tolerance.json, tolerance_samples.csv, report.json and report.html, each whole or not at all.
Status writeOutputs(const std::string& dir, const std::string& scenePath, const ToleranceSummary& s,
                    const std::vector<Judged>& judged, const std::vector<FunctionTolerance>& studies,
                    const ToleranceRunInfo& info, const SourceFarFieldAccumulator& far) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{dir, 0, 0, "cannot create the output folder: " + ec.message()};
  const std::filesystem::path out(dir);
  const bool lamp = !judged[0].name.empty();
  LAMPYRIS_TRY(writeFileAtomically((out / "tolerance.json").string(),
                                   toleranceJson(s, scenePath, info, lamp ? &studies : nullptr)));
  LAMPYRIS_TRY(
      writeFileAtomically((out / "tolerance_samples.csv").string(), toleranceSamplesCsv(s, lamp ? &studies : nullptr)));
  return writeToleranceReports(dir, scenePath, s, judged, studies, info, far);
}

int toleranceCommand(const std::vector<std::string>& argsIn) {
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpuStart = std::clock();
  std::vector<std::string> args = argsIn;
  auto minYield = takeMinYield(args);
  if (!minYield) return fail(minYield.error());
  auto options = parseRunOptions(args);
  if (!options) return fail(options.error());
  if (options->resume) return fail("option --resume: tolerance has no checkpoint to resume from");
  auto scene = loadScene(options->scenePath);
  if (!scene) return fail(scene.error());
  if (!scene->tolerances)
    return fail(Error{scene->path, 0, 0, "found no `tolerances:` block, expected one for tolerance"});
  auto judged = judgedOf(*scene);
  if (!judged) return fail(judged.error());

  const int threads = options->threads.value_or(tbb::info::default_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  SourceFarFieldAccumulator far(*scene->intensity, scene->sources.size());
  const StopSignalsCaught signals(true);
  const std::function<bool()> stopRequested = stopRequestOr({});
  auto run = traceSources(*scene, *options, far, stopRequested);
  if (!run) return fail(run.error());
  if (run->reason == StopReason::Interrupted)
    return reportInterrupted("the far field after pass " + std::to_string(run->passes));
  ToleranceRunInfo info;
  info.nominal = *run;
  const SampleTraceBudget budget{options->seed.value_or(scene->trace.seed), run->passes, scene->trace.photonsPerPass,
                                 stopRequested};
  std::vector<FunctionTolerance> studies;
  for (const Judged& j : *judged) {
    auto summary = study(*scene, j.reg, far, budget, info, j.fluxFactors);
    if (MpiWorld::instance().broadcast(stopRequested() ? 1 : 0) != 0) return reportInterrupted("the samples");
    if (!summary) return fail(summary.error());
    studies.push_back({j.name, std::move(*summary)});
  }
  std::vector<std::string> names;
  std::vector<ToleranceSummary> summaries;
  for (const auto& f : studies) {
    names.push_back(f.name);
    summaries.push_back(f.summary);
  }
  const std::optional<ToleranceSummary> summary =
      studies.size() == 1 && names[0].empty() ? studies[0].summary : lampTolerance(names, summaries);
  info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  info.cpuSeconds = double(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  const ToleranceSummary& s = *summary;
  const int exitCode = s.yieldLo >= *minYield ? kExitOk : kExitCheckFailed;
  if (!MpiWorld::instance().isRoot()) return exitCode;
  if (Status w = writeOutputs(options->outDir, options->scenePath, *summary, *judged, studies, info, far); !w)
    return fail(w.error());
  std::printf("%s: yield %.4f (95 %% interval %.4f … %.4f) over %ld samples: %ld pass, %ld fail, %ld undecided%s%s\n",
              std::filesystem::path(options->scenePath).filename().string().c_str(), s.yield(), s.yieldLo, s.yieldHi,
              s.samples, s.passed, s.failed, s.undecided,
              s.firstToFail.empty() ? "" : "; first to fail: ", s.firstToFail.c_str());
  std::printf("far field: %ld passes, %.4g photons, noise %.3g%%, %.1f s", run->passes, double(run->photons),
              run->noise * 100, run->seconds);
  if (info.retracedSamples > 0)
    std::printf("; %ld samples re-traced with the same photons, %.1f s", info.retracedSamples, info.retraceSeconds);
  std::printf("; total %.1f s (CPU %.1f s", info.seconds, info.cpuSeconds);
  if (MpiWorld::instance().size() > 1)
    std::printf(" on rank 0 of %d)\n", MpiWorld::instance().size());
  else
    std::printf(")\n");
  return exitCode;
}

const CommandRegistration registration{
    {"tolerance",
     "tolerance SCENE --out DIR [--min-yield Y] [run options]   yield of the scene's tolerances against its regulation",
     toleranceCommand}};

}  // namespace

}  // namespace lampyris::app
