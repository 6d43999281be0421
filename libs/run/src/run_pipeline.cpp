#include "lampyris/run/run_pipeline.h"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "illuminance_stage.h"
#include "image_stage.h"
#include "lampyris/core/text.h"
#include "lampyris/photometry/eulumdat_grid.h"
#include "lampyris/photometry/ies.h"
#include "lampyris/run/args.h"
#include "lampyris/run/checkpoint.h"
#include "lampyris/run/mpi_world.h"
#include "lampyris/run/stage_runner.h"
#include "lampyris/run/stop_signals.h"
#include "lampyris/trace/far_field/forward_and_receivers.h"
#include "lampyris/trace/lights/light.h"
#include "lampyris/trace/output/illuminance_output.h"
#include "lampyris/trace/output/image_output.h"
#include "lampyris/trace/path/embree_scene.h"
#include "path_class_checkpoint.h"
#include "progress_line.h"
#include "run_json.h"
#include "snapshots.h"

namespace lampyris::app {

namespace {

Result<double> parseNumber(const std::string& flag, const std::string& text, double lo) {
  auto v = parseDouble(text);
  if (!v || !std::isfinite(*v) || *v < lo) {
    char bound[32];
    std::snprintf(bound, sizeof bound, "%g", lo);
    return Error{"", 0, 0, "option " + flag + ": found '" + text + "', expected a number ≥ " + bound};
  }
  return *v;
}

// What every stage of this run shares: the MPI world, the stop request, its progress line and
// the run's checkpoint writes (none without files).
StageContext stageContext(RunOutcome& r, const RunOptions& o, const std::string& stage) {
  return {&MpiWorld::instance(), stopRequestOr(o.interrupted), progressLine(stage, o), o.resume,
          o.writeFiles ? &r.checkpointWrites : nullptr};
}

// With `functions:`, the far field keeps a tally per source group (FunctionFarFields), in
// checkpoint_functions.lampyris beside the far field's.
StageCheckpoint functionsCheckpoint(FunctionFarFields* f, const RunOptions& o, const ImageCheckpointKey& key) {
  if (!f) return {};
  const std::string path = (std::filesystem::path(o.outDir) / "checkpoint_functions.lampyris").string();
  return {[f, path, key]() -> Status {
            LAMPYRIS_ASSIGN_OR_RETURN(const std::string bytes, readBytesOnRoot(path, MpiWorld::instance()));
            LAMPYRIS_ASSIGN_OR_RETURN(const std::vector<double> v, parseNumbersCheckpoint(bytes, path, key));
            if (!f->tallies().restore(v))
              return Error{path, 0, 0, "found tallies of another grid or other sources, expected this scene's"};
            return {};
          },
          [f, path, key] { return writeNumbersCheckpoint(path, key, f->tallies().state()); }};
}

// The far field: forward photons pass after pass, checkpointed after each round. With
// `receivers` (illuminance receivers or part irradiance in the scene), the same photon passes
// feed them too (ForwardAndReceiversEstimate): the stage runs until the far field's rules and
// the receivers' noise target both hold, and checkpoints both.
Result<DriverSummary> traceFarField(RunOutcome& r, const RunOptions& o, const EmbreeScene& embree, uint64_t sceneHash,
                                    double maxSeconds, IlluminanceSetup* receivers) {
  FarFieldAccumulator acc(*r.scene.intensity);
  ForwardTracer tracer(r.scene, embree, acc);
  const TraceSettings& t = r.scene.trace;
  const uint64_t seed = o.seed.value_or(t.seed);
  const std::string checkpointPath = (std::filesystem::path(o.outDir) / "checkpoint.lampyris").string();
  const CheckpointKey key{sceneHash, seed, t.photonsPerPass, acc.binCount()};
  const MpiWorld& world = MpiWorld::instance();
  FarFieldEstimate far(tracer, acc, seed, t.photonsPerPass);
  const std::string pathsPath = pathClassCheckpointPath(o.outDir, "far_field");
  const ImageCheckpointKey pathsKey = pathClassCheckpointKey("far_field", 1, sceneHash, seed, t.photonsPerPass);
  const bool paths = tracer.keepsPathClasses();
  std::optional<FunctionFarFields> functions;
  if (!r.scene.functions.empty()) {
    functions.emplace(r.scene, *r.scene.intensity);
    tracer.keepPerGroup(functions->groupOfSource(), functions->groupCount());
    tracer.emphasiseSources(functions->sourceEmphasis());
    far.keepPerSource(&functions->tallies());
  }
  const StageCheckpoint fns = functionsCheckpoint(
      functions ? &*functions : nullptr, o,
      {sceneHash, seed, t.photonsPerPass, functions ? acc.binCount() * functions->groupCount() : 0, "functions"});
  const StageCheckpoint theirs = receivers ? receivers->checkpoint() : StageCheckpoint{};
  StageCheckpoint checkpoint;
  checkpoint.restore = [&]() -> Status {
    LAMPYRIS_ASSIGN_OR_RETURN(const Checkpoint cp, readCheckpointOnRoot(checkpointPath, key, world));
    acc.restore(cp.far);
    far.resume(cp.energy);
    if (paths) LAMPYRIS_TRY(restorePathClasses(pathsPath, pathsKey, {&far.pathClasses()}, acc.passes()));
    if (theirs.restore) LAMPYRIS_TRY(theirs.restore());
    if (fns.restore) LAMPYRIS_TRY(fns.restore());
    if (functions && functions->tallies().passes() != far.passes())
      return Error{checkpointPath, 0, 0,
                   "the functions' checkpoint is at another pass than the far field's, expected the same to resume"};
    if (receivers && receivers->estimate().passes() != far.passes())
      return Error{checkpointPath, 0, 0,
                   "the receivers' checkpoints are at another pass than the far field's, expected the same to resume"};
    return {};
  };
  checkpoint.save = [&] {
    Status written = writeCheckpoint(checkpointPath, key, acc.state(), far.energy());
    if (paths) keepFirstFailure(written, writePathClassCheckpoint(pathsPath, pathsKey, {&far.pathClasses()}));
    if (theirs.save) keepFirstFailure(written, theirs.save());
    if (fns.save) keepFirstFailure(written, fns.save());
    return written;
  };
  StageOptions so{{t.minPasses, t.maxPasses, o.targetNoise.value_or(t.targetNoise), maxSeconds}, {}};
  std::optional<ForwardAndReceiversEstimate> joint;
  if (receivers) joint.emplace(far, receivers->estimate());
  // The verdicts decide the far field; the receivers still need their noise target.
  auto receiversDone = [&] { return !receivers || receivers->estimate().noise() <= so.limits.targetNoise; };
  if (functions && o.functionsStopRule)
    so.stopRule = [&] { return o.functionsStopRule(*functions) && receiversDone(); };
  else if (o.stopRule)
    so.stopRule = [&] { return o.stopRule(acc.result()) && receiversDone(); };
  ProgressiveEstimate& traced = joint ? static_cast<ProgressiveEstimate&>(*joint) : far;
  std::optional<WorstFunctionNoise> worst;
  if (functions) worst.emplace(traced, *functions);
  ProgressiveEstimate& estimate = worst ? static_cast<ProgressiveEstimate&>(*worst) : traced;
  auto run =
      runStage(estimate, checkpoint, so, stageContext(r, o, receivers ? "far field and receivers" : "far field"));
  endProgressLine();
  if (!run) return run.error();
  const DriverSummary& s = *run;
  r.summary = {s.passes, s.photons, s.noise, s.seconds, s.reason, far.energy(), s.secondsToTarget};
  r.resumedFromPass = s.resumedFromPass;
  r.intensity = acc.result();
  r.functions = std::move(functions);
  if (r.functions)
    for (size_t f = 0; f < r.functions->size(); ++f) r.functionGrids.push_back(r.functions->grid(f));
  if (paths) r.farFieldPathClasses = pathClassReport(far.pathClasses(), r.scene, false);
  r.segmentsPerRank = world.gather(far.ownSegments());  // the receivers walk the same photons
  return s;
}

// A finished receivers' stage into the outcome.
void keepReceivers(RunOutcome& r, IlluminanceStage stage) {
  r.plan.notes.insert(r.plan.notes.end(), stage.notes.begin(), stage.notes.end());
  r.illuminance = std::move(stage.maps);
  r.partIrradiance = std::move(stage.parts);
  r.illuminanceSummary = stage.summary;
  if (stage.summary.reason == StopReason::Interrupted)
    r.interruptedIn = "the illuminance receivers after pass " + std::to_string(stage.summary.passes);
}

// The illuminance receivers alone (no far field), with their share of the time left.
Status traceReceivers(RunOutcome& r, const RunOptions& o, const EmbreeScene& embree, uint64_t sceneHash,
                      const std::function<double()>& secondsLeft) {
  const double seconds =
      MpiWorld::instance().broadcast(std::max(1.0, secondsLeft() / double(1 + imageJobs(r.scene).size())));
  auto stage = traceIlluminance(r.scene, o, embree, sceneHash, seconds, stageContext(r, o, "illuminance"));
  endProgressLine();
  if (!stage) return stage.error();
  keepReceivers(r, std::move(*stage));
  return {};
}

}  // namespace

Result<RunOptions> parseRunOptions(const std::vector<std::string>& args) {
  auto a = Args::parse(args, {"--out", "--threads", "--seed", "--max-seconds", "--target-noise"},
                       {"--resume", "--snapshots"});
  if (!a) return a.error();
  RunOptions o;
  if (a->positional().size() != 1)
    return Error{"", 0, 0, "expected one SCENE file, found " + std::to_string(a->positional().size())};
  o.scenePath = a->positional()[0];
  if (!a->has("--out")) return Error{"", 0, 0, "missing --out DIR"};
  o.outDir = a->get("--out");
  if (a->has("--threads")) {
    auto v = parseInt(a->get("--threads"));
    if (!v || *v < 1 || *v > 65536)
      return Error{"", 0, 0,
                   "option --threads: found '" + a->get("--threads") + "', expected a whole number 1 … 65536"};
    o.threads = int(*v);
  }
  if (a->has("--seed")) {
    auto v = parseInt(a->get("--seed"));
    if (!v || *v < 0)
      return Error{"", 0, 0,
                   "option --seed: found '" + a->get("--seed") + "', expected a whole number 0 … 9223372036854775807"};
    o.seed = uint64_t(*v);
  }
  if (a->has("--max-seconds")) {
    auto v = parseNumber("--max-seconds", a->get("--max-seconds"), 0);
    if (!v) return v.error();
    o.maxSeconds = *v;
  }
  if (a->has("--target-noise")) {
    auto v = parseNumber("--target-noise", a->get("--target-noise"), 0);
    if (!v) return v.error();
    o.targetNoise = *v;
  }
  o.resume = a->has("--resume");
  o.snapshots = a->has("--snapshots");
  return o;
}

Result<RunOutcome> runScene(const RunOptions& o) {
  LAMPYRIS_ASSIGN_OR_RETURN(Scene scene, loadScene(o.scenePath));
  return runScene(o, std::move(scene));
}

Result<RunOutcome> runScene(const RunOptions& o, Scene scene) {
  RunOutcome r{std::move(scene), {}, {}, {}};
  LAMPYRIS_TRY(runSceneInto(r, o));
  return r;
}

Status runSceneInto(RunOutcome& r, const RunOptions& o) {
  r.writesOutputs = MpiWorld::instance().isRoot();
  r.plan = planRun(r.scene);
  if (o.skipFarField && r.plan.farField) {
    r.plan.farField = false;
    for (auto& n : r.plan.notes)
      if (n.starts_with("far field:")) n = "far field skipped (sun-sweep): detectors.intensity orients the images";
  }
  const size_t receiverStages = r.scene.illuminance.empty() && !r.scene.partIrradiance ? 0 : 1;
  if (!r.plan.farField && !r.plan.cameraPass && receiverStages == 0)
    return Error{o.scenePath, 0, 0,
                 "found no detectors, expected detectors: intensity, images, illuminance and/or part_irradiance"};
  std::error_code ec;
  if (o.writeFiles) std::filesystem::create_directories(o.outDir, ec);
  if (ec) return Error{o.outDir, 0, 0, "cannot create the output folder: " + ec.message()};

  const int threads = o.threads.value_or(tbb::info::default_concurrency());
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  std::unique_ptr<EmbreeScene> built;
  if (!o.embree) {
    LAMPYRIS_ASSIGN_OR_RETURN(built, EmbreeScene::build(r.scene));
  }
  const EmbreeScene* embree = o.embree ? o.embree : built.get();
  const IntensityDetector* frame = r.scene.intensity ? &*r.scene.intensity : nullptr;
  const LightSampler lights(r.scene);
  for (size_t i = 0; i < lights.size(); ++i) r.plan.notes.push_back(lights.light(i).describe());
  for (const auto& img : r.scene.images) {  // the plan of each image (a function's is the same)
    const ImagePlan ip = planImage(r.scene, *embree, img, frame, ImageMethod::Auto);
    r.plan.notes.insert(r.plan.notes.end(), ip.notes.begin(), ip.notes.end());  // each names its image
  }
  if (showProgress() || std::getenv("LAMPYRIS_PRINT_PLAN")) std::fprintf(stderr, "%s", describe(r.plan).c_str());
  // The time limit covers the whole run: the far field and each image get an equal share, and
  // what a stage leaves unused (a far field stopped early by its verdicts) goes to the next.
  const double maxSeconds = o.maxSeconds.value_or(r.scene.trace.maxSeconds);
  const auto runStart = std::chrono::steady_clock::now();
  auto secondsLeft = [&] {
    return maxSeconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - runStart).count();
  };
  const std::vector<ImageJob> images = imageJobs(r.scene);
  const double share = maxSeconds / double((r.plan.farField ? 1 : 0) + receiverStages + images.size());
  // The scene file's fingerprint keys every checkpoint of this run (read once).
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string sceneText,
                            o.writeFiles ? readWholeFile(o.scenePath) : Result<std::string>(std::string()));
  const uint64_t sceneHash = fingerprint(sceneText);
  const std::function<bool()> stopRequested = stopRequestOr(o.interrupted);
  const StopSignalsCaught signals(!o.interrupted);
  if (r.plan.farField) {  // with receivers, they share the far field's photon passes and time
    std::optional<IlluminanceSetup> receivers;
    if (receiverStages) receivers.emplace(r.scene, o, *embree, sceneHash);
    LAMPYRIS_ASSIGN_OR_RETURN(
        DriverSummary s,
        traceFarField(r, o, *embree, sceneHash, share * double(1 + receiverStages), receivers ? &*receivers : nullptr));
    if (receivers) {  // the receivers' own photons and noise, the shared passes' stop
      s.photons = receivers->estimate().photons();
      s.noise = receivers->estimate().noise();
      keepReceivers(r, receivers->results(s));
    }
  }
  // Images share out their passes over the ranks (ImageOptions::allGather); rank 0 writes.
  // After a SIGINT/SIGTERM no stage starts (rank 0's signal decides, so all ranks agree): the
  // images not begun keep their checkpoints for --resume, and no empty image is written.
  if (r.plan.farField && r.summary.reason == StopReason::Interrupted)
    r.interruptedIn = std::string(receiverStages ? "the far field and receivers" : "the far field") + " after pass " +
                      std::to_string(r.summary.passes);
  if (receiverStages && !r.plan.farField && !r.interrupted())
    LAMPYRIS_TRY(traceReceivers(r, o, *embree, sceneHash, secondsLeft));
  LAMPYRIS_TRY(traceImages(r, o, images, *embree, sceneHash, secondsLeft, stopRequested));
  if (!r.writesOutputs || !o.writeFiles) return {};
  return writeResultFiles(r, o);
}

Status writeResultFiles(const RunOutcome& r, const RunOptions& o) {
  const int threads = o.threads.value_or(tbb::info::default_concurrency());
  const std::filesystem::path out(o.outDir);
  const std::string title = std::filesystem::path(o.scenePath).filename().string();
  if (r.intensity) {
    LAMPYRIS_TRY(writeFileAtomically((out / "intensity.csv").string(), intensityCsv(*r.intensity)));
    LAMPYRIS_TRY(writeFileAtomically((out / "intensity.ies").string(),
                                     writeIesLm63_2019(*r.intensity, "Lampyris simulation of " + title)));
    LAMPYRIS_TRY(
        writeEulumdatFileOfGrid((out / "intensity.ldt").string(), *r.intensity, "Lampyris simulation of " + title));
  }
  if (r.functions)
    for (size_t f = 0; f < r.functions->size(); ++f) {
      const std::string name = r.functions->name(f);
      const IntensityGrid& g = r.functionGrids[f];
      LAMPYRIS_TRY(writeFileAtomically((out / ("intensity_" + name + ".csv")).string(), intensityCsv(g)));
      LAMPYRIS_TRY(writeFileAtomically((out / ("intensity_" + name + ".ies")).string(),
                                       writeIesLm63_2019(g, "Lampyris simulation of " + title + ", function " + name)));
      LAMPYRIS_TRY(writeEulumdatFileOfGrid((out / ("intensity_" + name + ".ldt")).string(), g,
                                           "Lampyris simulation of " + title + ", function " + name));
    }
  for (const auto& m : r.illuminance) LAMPYRIS_TRY(writeIlluminanceFiles(m, o.outDir));
  if (r.partIrradiance)
    LAMPYRIS_TRY(writeFileAtomically((out / "part_irradiance.csv").string(), partIrradianceCsv(*r.partIrradiance)));
  LAMPYRIS_TRY(writeFileAtomically((out / "run.json").string(), runJson(r, o, threads)));
  return {};
}

int reportInterrupted(const RunOutcome& r) {
  if (r.writesOutputs)  // rank 0 alone under mpirun
    std::fprintf(stderr, "lampyris: interrupted in %s; results so far written; continue with --resume\n",
                 r.interruptedIn.c_str());
  return kExitInterrupted;
}

}  // namespace lampyris::app
