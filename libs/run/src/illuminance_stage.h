#pragma once
// The illuminance receivers' and part irradiance's stage of `lampyris run`: each receiver's
// method resolved first (chooseReceiverMethods: `auto` by a pilot of photons), then forward
// photons pass after pass (the forward stream; one pass feeds binned receivers and parts, and in
// a scene with a far field it is the far field's own pass: traceFarField) with, in the same
// passes, each bidirectional receiver's camera pass and photons (receiver_camera_pass.h), until
// the noise target, the time share or an interrupt, shared out over MPI ranks as the far field
// is. After every round each receiver's tallies are checkpointed in
// checkpoint_illuminance_<name>.lampyris, part irradiance's in checkpoint_part_irradiance.lampyris
// (the image checkpoint's format, keyed by the receiver's name or "part irradiance" and the cell
// count); --resume continues from them.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lampyris/core/json_writer.h"
#include "lampyris/run/stage_runner.h"
#include "lampyris/trace/path/embree_scene.h"
#include "lampyris/trace/receivers/illuminance.h"

namespace lampyris::app {

struct RunOptions;
struct RunOutcome;

struct IlluminanceStage {
  std::vector<IlluminanceMap> maps;  // in the scene's order
  std::vector<std::string> notes;    // for the run plan: each receiver's method and why, its camera pass
  std::optional<PartIrradianceResult> parts;
  DriverSummary summary;
  std::vector<long> segmentsPerRank;  // rank 0's copy
};

// The stage's receivers (their methods resolved, `auto` by a pilot), part irradiance, tracer and
// estimate, for the stage alone (traceIlluminance) or sharing the far field's photon passes
// (the far-field stage with receivers).
class IlluminanceSetup {
 public:
  IlluminanceSetup(const Scene& scene, const RunOptions& options, const EmbreeScene& embree, uint64_t sceneHash);
  IlluminanceSetup(const IlluminanceSetup&) = delete;
  IlluminanceSetup& operator=(const IlluminanceSetup&) = delete;
  [[nodiscard]] IlluminanceEstimate& estimate() { return *estimate_; }
  // Every receiver's, part irradiance's and the path classes' checkpoints, restored and written
  // together.
  [[nodiscard]] StageCheckpoint checkpoint();
  // The maps, part irradiance, notes and segments once the passes are done.
  [[nodiscard]] IlluminanceStage results(const DriverSummary& summary) const;

 private:
  const Scene& scene_;
  const RunOptions& options_;
  uint64_t sceneHash_, seed_;
  std::vector<std::string> notes_;
  std::optional<ReceiverSet> receivers_;
  std::optional<PartPatches> parts_;
  std::optional<IlluminanceTracer> tracer_;
  std::optional<IlluminanceEstimate> estimate_;
};

// Through the stage runner with the run's `context` (its MPI world, stop request, progress line
// and checkpoint writes).
Result<IlluminanceStage> traceIlluminance(const Scene& scene, const RunOptions& options, const EmbreeScene& embree,
                                          uint64_t sceneHash, double maxSeconds, const StageContext& context);

// run.json's "illuminance_stage" (passes, noise, stop), "illuminance" (the maps) and
// "part_irradiance", for a run that had the stage.
void writeIlluminanceStageJson(JsonWriter& json, const RunOutcome& outcome);

}  // namespace lampyris::app
