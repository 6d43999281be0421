#include "illuminance_stage.h"

#include <algorithm>
#include <filesystem>

#include "lampyris/run/checkpoint.h"
#include "lampyris/run/mpi_world.h"
#include "lampyris/run/run_pipeline.h"
#include "lampyris/trace/output/illuminance_output.h"
#include "lampyris/trace/receivers/receiver_camera_pass.h"
#include "path_class_checkpoint.h"

namespace lampyris::app {

namespace {

// The photons of the pilot that resolves `auto` receivers (chooseReceiverMethods): a pass's, at
// most this many.
constexpr long kMethodPilotPhotons = 200000;

// Accumulator i's checkpoint: receiver i's, or after the receivers part irradiance's.
struct CheckpointOf {
  std::string path;
  ImageCheckpointKey key;
};
CheckpointOf checkpointOf(const IlluminanceTracer& tracer, size_t i, const RunOptions& o, uint64_t sceneHash,
                          uint64_t seed, long photonsPerPass) {
  const ReceiverSet& rs = tracer.receivers();
  const bool receiver = i < rs.size();
  const std::string file = receiver ? "checkpoint_illuminance_" + rs.receiver(i).name : "checkpoint_part_irradiance";
  const size_t cells = receiver ? rs.cellsOf(i) : tracer.parts()->cellCount();
  // A bidirectional receiver's tallies are not a binned one's: its key says so.
  const std::string label = !receiver      ? "part irradiance"
                            : rs.binned(i) ? "illuminance " + rs.receiver(i).name
                                           : "illuminance " + rs.receiver(i).name + " (bidirectional)";
  return {(std::filesystem::path(o.outDir) / (file + ".lampyris")).string(),
          {sceneHash, seed, photonsPerPass, cells, label}};
}

std::vector<PathClassAccumulator*> pathsOf(IlluminanceEstimate& e) {
  std::vector<PathClassAccumulator*> out;
  for (PathClassAccumulator& a : e.pathClasses()) out.push_back(&a);
  return out;
}

// --resume: every receiver's checkpoint, part irradiance's and the path classes', all at the
// same pass (they are written together).
Status restore(IlluminanceEstimate& e, const IlluminanceTracer& tracer, const RunOptions& o, uint64_t sceneHash,
               uint64_t seed, long photonsPerPass) {
  const MpiWorld& world = MpiWorld::instance();
  for (size_t r = 0; r < e.accumulators().size(); ++r) {
    const CheckpointOf c = checkpointOf(tracer, r, o, sceneHash, seed, photonsPerPass);
    LAMPYRIS_ASSIGN_OR_RETURN(const std::string bytes, readBytesOnRoot(c.path, world));
    LAMPYRIS_ASSIGN_OR_RETURN(ImageTallies t, parseImageCheckpoint(bytes, c.path, c.key));
    if (r > 0 && t.passes != e.accumulators()[0].passes())
      return Error{c.path, 0, 0, "checkpoint at another pass than the first one's, expected the same to resume"};
    if (auto restored = e.restore(r, t); !restored) return Error{c.path, 0, 0, restored.error().message};
  }
  if (!e.pathClasses().empty())
    LAMPYRIS_TRY(restorePathClasses(
        pathClassCheckpointPath(o.outDir, "illuminance"),
        pathClassCheckpointKey("illuminance", tracer.receivers().size(), sceneHash, seed, photonsPerPass), pathsOf(e),
        e.accumulators()[0].passes()));
  e.refresh();
  return {};
}

// After every round: every receiver's checkpoint, part irradiance's and the path classes' (atomic
// each: a killed run keeps its last round); the first failure.
Status save(IlluminanceEstimate& e, const IlluminanceTracer& tracer, const RunOptions& o, uint64_t sceneHash,
            uint64_t seed, long photonsPerPass) {
  Status written;
  for (size_t r = 0; r < e.accumulators().size(); ++r) {
    const CheckpointOf c = checkpointOf(tracer, r, o, sceneHash, seed, photonsPerPass);
    keepFirstFailure(written, writeImageCheckpoint(c.path, c.key, e.accumulators()[r].tallies()));
  }
  if (!e.pathClasses().empty()) {
    const auto paths = pathsOf(e);
    keepFirstFailure(
        written, writePathClassCheckpoint(
                     pathClassCheckpointPath(o.outDir, "illuminance"),
                     pathClassCheckpointKey("illuminance", tracer.receivers().size(), sceneHash, seed, photonsPerPass),
                     std::vector<const PathClassAccumulator*>(paths.begin(), paths.end())));
  }
  return written;
}

}  // namespace

IlluminanceSetup::IlluminanceSetup(const Scene& scene, const RunOptions& o, const EmbreeScene& embree,
                                   uint64_t sceneHash)
    : scene_(scene), options_(o), sceneHash_(sceneHash), seed_(o.seed.value_or(scene.trace.seed)) {
  const TraceSettings& t = scene.trace;
  std::vector<IlluminanceReceiver> resolved = scene.illuminance;
  const auto choices = chooseReceiverMethods(scene, embree, seed_, std::min(t.photonsPerPass, kMethodPilotPhotons));
  for (size_t r = 0; r < resolved.size(); ++r) {
    resolved[r].method = choices[r].method;
    notes_.push_back(choices[r].note);
  }
  receivers_.emplace(resolved);
  if (scene.partIrradiance) parts_.emplace(scene, *scene.partIrradiance);
  tracer_.emplace(scene, embree, *receivers_, parts_ ? &*parts_ : nullptr);
  estimate_.emplace(*tracer_, seed_, t.photonsPerPass);
  if (const ReceiverCameraPasses* c = estimate_->cameraPasses()) {
    for (size_t r = 0; r < receivers_->size(); ++r)
      if (const ImagePlan* plan = c->plan(r)) notes_.insert(notes_.end(), plan->notes.begin(), plan->notes.end());
    notes_.insert(notes_.end(), c->photonNotes().begin(), c->photonNotes().end());
  }
}

StageCheckpoint IlluminanceSetup::checkpoint() {
  const long photons = scene_.trace.photonsPerPass;
  return {[this, photons] { return restore(*estimate_, *tracer_, options_, sceneHash_, seed_, photons); },
          [this, photons] { return save(*estimate_, *tracer_, options_, sceneHash_, seed_, photons); }};
}

IlluminanceStage IlluminanceSetup::results(const DriverSummary& summary) const {
  IlluminanceStage out;
  out.notes = notes_;
  out.summary = summary;
  for (size_t r = 0; r < receivers_->size(); ++r) {
    out.maps.push_back(illuminanceMap(*receivers_, r, estimate_->accumulators()[r]));
    if (!estimate_->pathClasses().empty() && receivers_->binned(r))
      out.maps.back().pathClasses = pathClassReport(estimate_->pathClasses()[r], scene_, true);
  }
  if (parts_) out.parts = partIrradiance(*parts_, *estimate_->partAccumulator());
  out.segmentsPerRank = MpiWorld::instance().gather(estimate_->ownSegments());
  return out;
}

Result<IlluminanceStage> traceIlluminance(const Scene& scene, const RunOptions& o, const EmbreeScene& embree,
                                          uint64_t sceneHash, double maxSeconds, const StageContext& context) {
  const TraceSettings& t = scene.trace;
  IlluminanceSetup setup(scene, o, embree, sceneHash);
  const StageOptions so{{t.minPasses, t.maxPasses, o.targetNoise.value_or(t.targetNoise), maxSeconds}, {}};
  LAMPYRIS_ASSIGN_OR_RETURN(const DriverSummary summary, runStage(setup.estimate(), setup.checkpoint(), so, context));
  return setup.results(summary);
}

void writeIlluminanceStageJson(JsonWriter& j, const RunOutcome& r) {
  if (r.illuminance.empty() && !r.partIrradiance) return;
  const DriverSummary& is = r.illuminanceSummary;
  j.key("illuminance_stage").beginObject().field("passes", is.passes).field("photons", is.photons);
  j.field("resumed_from_pass", is.resumedFromPass);
  j.field("noise_reached", is.noise).field("seconds", is.seconds).field("stopped_by", toString(is.reason));
  j.endObject();
  if (!r.illuminance.empty()) {
    j.key("illuminance").beginArray();
    for (const auto& m : r.illuminance) writeIlluminanceJson(j, m);
    j.endArray();
  }
  if (r.partIrradiance) writePartIrradianceJson(j.key("part_irradiance"), *r.partIrradiance, r.scene);
}

}  // namespace lampyris::app
