#pragma once
// `lampyris run` as a function, so `evaluate` can run then check: load the scene, plan, trace
// pass by pass with checkpoints, and write the contract's files, each whole or not at all.
#include <cmath>
#include <functional>
#include <optional>
#include <string>

#include "lampyris/photometry/intensity_grid.h"
#include "lampyris/run/function_far_fields.h"
#include "lampyris/run/stage_runner.h"
#include "lampyris/scene/run_plan.h"
#include "lampyris/scene/scene.h"
#include "lampyris/trace/far_field/far_field_estimate.h"
#include "lampyris/trace/images/image_render.h"
#include "lampyris/trace/receivers/illuminance.h"

namespace lampyris::app {

// What a progress callback is told after every pass of the far field or of an image.
struct RunProgress {
  std::string stage;  // "far field" or "image 'hv'"
  long passes = 0, photons = 0;
  double noise = NAN;  // far field: rms rel. standard error at the brightest 10 % of bins; images: NaN
  double seconds = 0;  // since the stage began
};

struct RunOptions {
  std::string scenePath, outDir;
  std::optional<int> threads;
  std::optional<uint64_t> seed;
  std::optional<double> maxSeconds, targetNoise;
  bool resume = false;
  bool snapshots = false;  // --snapshots: each image's convergence in OUT/snapshots/ (snapshots.h)
  // Optional outside stop rule (the regulation's "every verdict decided").
  std::function<bool(const IntensityGrid&)> stopRule;
  // With `functions:` in the scene, the stop rule on every function's far field instead.
  std::function<bool(const FunctionFarFields&)> functionsStopRule;
  // For a caller that keeps its scene between runs (the Python API):
  const EmbreeScene* embree = nullptr;               // built from this very scene; null: built here
  bool writeFiles = true;                            // false: no folder, files or checkpoints (writeResultFiles later)
  std::function<bool()> interrupted;                 // set: asked instead of catching SIGINT/SIGTERM
  std::function<void(const RunProgress&)> progress;  // optional, after every pass of every stage
  std::vector<std::string> sceneEdits;               // run.json "scene_edits": what changed since the file was read
  bool skipFarField = false;  // sun-sweep: no far field (detectors.intensity still orients the images)
};

struct RunOutcome {
  Scene scene;
  RunPlan plan;
  std::optional<IntensityGrid> intensity;              // every source at its flux_lm
  std::optional<FunctionFarFields> functions;          // with `functions:` in the scene: their tallies
  std::vector<IntensityGrid> functionGrids;            // and each one's far field, in the scene's order
  std::optional<PathClassReport> farFieldPathClasses;  // with `trace: path_classes`
  ProgressiveSummary summary;
  // Where a SIGINT/SIGTERM stopped the run ("" when it finished): the far field, an image or
  // between stages.
  std::string interruptedIn;
  [[nodiscard]] bool interrupted() const { return !interruptedIn.empty(); }
  std::vector<ImageResult> images;
  std::vector<std::string> imagePngs;  // written image_<name>.png paths, for the report
  // This process writes the files: always, but under MPI only rank 0 (the others hold the same
  // far field and return the same summary, without images).
  bool writesOutputs = true;
  long resumedFromPass = 0;                            // passes read from the checkpoint (--resume)
  CheckpointWrites checkpointWrites;                   // a failed one: run.json "resume_possible": false
  std::vector<long> segmentsPerRank;                   // ray segments each rank traced (rank 0's copy)
  std::vector<IlluminanceMap> illuminance;             // the receivers' maps, in the scene's order
  DriverSummary illuminanceSummary;                    // their stage's passes, noise, stop
  std::optional<PartIrradianceResult> partIrradiance;  // the same stage's absorbed power on parts
};

// Parses the common options of run/evaluate: SCENE --out DIR [--threads N] [--seed S]
// [--max-seconds T] [--target-noise E] [--resume] [--snapshots].
Result<RunOptions> parseRunOptions(const std::vector<std::string>& args);

// Traces an already loaded scene (so `evaluate` reads it once). Under mpirun every rank calls
// it; they share the far field's photons (mpi_world.h).
Result<RunOutcome> runScene(const RunOptions& options, Scene scene);
// Loads options.scenePath, then as above.
Result<RunOutcome> runScene(const RunOptions& options);
// As runScene, on outcome.scene, which stays in `outcome` whatever happens: a caller keeping
// its scene between runs has it back after an error too.
Status runSceneInto(RunOutcome& outcome, const RunOptions& options);
// intensity.csv, intensity.ies and run.json into options.outDir, each whole or not at all (the
// images' files are written by writeImageFiles as each image finishes).
Status writeResultFiles(const RunOutcome& outcome, const RunOptions& options);

// For an interrupted run: says on stderr where it stopped and how to go on; returns 130.
int reportInterrupted(const RunOutcome& outcome);

}  // namespace lampyris::app
