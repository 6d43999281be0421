#include "image_stage.h"

#include <filesystem>

#include "lampyris/run/checkpoint.h"
#include "lampyris/run/mpi_world.h"
#include "lampyris/trace/output/image_output.h"
#include "path_class_checkpoint.h"
#include "progress_line.h"
#include "snapshots.h"

namespace lampyris::app {

std::vector<ImageJob> imageJobs(const Scene& scene) {
  std::vector<ImageJob> jobs;
  for (size_t i = 0; i < scene.images.size(); ++i) {
    if (scene.functions.empty()) {
      jobs.push_back({scene.images[i], i, std::nullopt});
      continue;
    }
    for (size_t f = 0; f < scene.functions.size(); ++f) {
      ImageDetector image = scene.images[i];
      image.name += "_" + scene.functions[f].name;
      jobs.push_back({std::move(image), i, f});
    }
  }
  return jobs;
}

FunctionFluxes::FunctionFluxes(Scene& scene, std::optional<size_t> function) : scene_(scene) {
  if (!function) return;
  const std::vector<double>& factors = scene.functions[*function].fluxFactors;
  for (size_t s = 0; s < scene.sources.size(); ++s) {
    Source& src = scene.sources[s];
    saved_.push_back({src.fluxLm, src.sun ? src.sun->illuminanceLx : 0});
    src.fluxLm *= factors[s];
    if (src.sun) src.sun->illuminanceLx *= factors[s];
  }
}

FunctionFluxes::~FunctionFluxes() {
  for (size_t s = 0; s < saved_.size(); ++s) {
    scene_.sources[s].fluxLm = saved_[s].first;
    if (scene_.sources[s].sun) scene_.sources[s].sun->illuminanceLx = saved_[s].second;
  }
}

namespace {

// One image, checkpointed after every round in checkpoint_image_<name>.lampyris. With --resume
// it continues from that file; an image the stopped run had not begun starts from pass 0.
Result<ImageResult> traceImage(RunOutcome& r, const RunOptions& o, const EmbreeScene& embree, uint64_t sceneHash,
                               const ImageDetector& image, ImageOptions io) {
  const IntensityDetector* frame = r.scene.intensity ? &*r.scene.intensity : nullptr;
  const MpiWorld& world = MpiWorld::instance();
  const ImageCheckpointKey key{sceneHash, io.seed, io.photonsPerPass, size_t(image.width) * size_t(image.height),
                               image.name};
  const std::string path =
      (std::filesystem::path(o.outDir) / ("checkpoint_image_" + image.name + ".lampyris")).string();
  // With path classes, theirs beside it (checkpoint_paths_image_<name>.lampyris).
  const bool paths = r.scene.trace.pathClasses.on;
  PathClassAccumulator classes;
  const std::string pathsPath = pathClassCheckpointPath(o.outDir, "image_" + image.name);
  const ImageCheckpointKey pathsKey =
      pathClassCheckpointKey("image_" + image.name, 1, sceneHash, io.seed, io.photonsPerPass);
  if (paths) io.pathClasses = &classes;
  ImageTallies restored;
  if (o.resume && o.writeFiles && world.broadcast(world.isRoot() && std::filesystem::exists(path) ? 1 : 0) == 1) {
    auto bytes = readBytesOnRoot(path, world);
    if (!bytes) return bytes.error();
    auto t = parseImageCheckpoint(*bytes, path, key);
    if (!t) return t.error();
    restored = std::move(*t);
    io.resumeFrom = &restored;
    if (paths) LAMPYRIS_TRY(restorePathClasses(pathsPath, pathsKey, {&classes}, restored.passes));
  }
  io.checkpoint = [&](const ImageTallies& t) {
    if (!o.writeFiles || !world.isRoot()) return;
    Status written = writeImageCheckpoint(path, key, t);  // atomic: a killed run keeps its last round
    if (paths) keepFirstFailure(written, writePathClassCheckpoint(pathsPath, pathsKey, {&classes}));
    r.checkpointWrites.record(written);
  };
  io.progress = progressLine("image '" + image.name + "'", o);
  SnapshotRecorder snapshots;
  const bool withSnapshots = o.snapshots && o.writeFiles && world.isRoot();
  if (withSnapshots)
    io.afterPass = [&](long passes, double, const std::vector<double>& Y) { snapshots.afterPass(passes, Y); };
  auto result = renderImage(r.scene, embree, image, frame, io);
  endProgressLine();
  if (result && withSnapshots && result->passes > 0) LAMPYRIS_TRY(snapshots.write(*result, o.outDir));
  return result;
}

}  // namespace

Status traceImages(RunOutcome& r, const RunOptions& o, const std::vector<ImageJob>& jobs, const EmbreeScene& embree,
                   uint64_t sceneHash, const std::function<double()>& secondsLeft,
                   const std::function<bool()>& stopRequested) {
  const MpiWorld& world = MpiWorld::instance();
  for (size_t i = 0; i < jobs.size() && !r.interrupted(); ++i) {
    const std::string& name = jobs[i].image.name;
    if (world.broadcast(stopRequested() ? 1 : 0) != 0) {
      r.interruptedIn = "before image '" + name + "'";
      break;
    }
    ImageOptions io = imageOptionsFromScene(r.scene);
    io.seed = o.seed.value_or(r.scene.trace.seed);
    io.streamSalt = jobs[i].sceneImage;
    // Rank 0's time budget on every rank: the ranks' stop decisions must agree.
    io.limits.maxSeconds = world.broadcast(std::max(1.0, secondsLeft() / double(jobs.size() - i)));
    if (o.targetNoise) io.limits.targetNoise = *o.targetNoise;
    io.interrupted = stopRequested;
    const MpiExchange exchange(world);
    if (world.size() > 1) io.exchange = &exchange;
    Result<ImageResult> traced = [&] {
      const FunctionFluxes lit(r.scene, jobs[i].function);
      return traceImage(r, o, embree, sceneHash, jobs[i].image, io);
    }();
    LAMPYRIS_ASSIGN_OR_RETURN(ImageResult img, std::move(traced));
    if (jobs[i].function) img.function = r.scene.functions[*jobs[i].function].name;
    if (img.reason == StopReason::Interrupted)
      r.interruptedIn = "image '" + name + "' after pass " + std::to_string(img.passes);
    if (r.interrupted() && img.passes == 0) break;  // stopped before its first pass: nothing to write
    if (r.writesOutputs && o.writeFiles) LAMPYRIS_TRY(writeImageFiles(img, o.outDir));
    if (o.writeFiles)
      r.imagePngs.push_back((std::filesystem::path(o.outDir) / ("image_" + img.name + ".png")).string());
    r.images.push_back(std::move(img));
  }
  return {};
}

}  // namespace lampyris::app
