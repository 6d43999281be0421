#pragma once
// One stage of a run (the far field, the illuminance receivers, a tolerance study's far fields)
// around the progressive driver (progressive.h): given the stage's estimate and its checkpoint
// codec, it validates the stage's limits once, restores the estimate when resuming, builds the
// driver's options once (limits, stop rule, interrupt, progress, MPI exchange), runs the driver
// and writes the checkpoint after every round, reporting a failed write. Images run their
// driver inside renderImage (libs/trace) and report their checkpoint writes here too
// (CheckpointWrites).
#include <functional>
#include <string>

#include "lampyris/core/error.h"
#include "lampyris/trace/path/progressive.h"

namespace lampyris::app {

class MpiWorld;

// The checkpoint writes of one run. The first that fails is reported on stderr, once, as one
// warning line naming the file and the error; run.json then says "resume_possible": false
// (a later --resume would continue from an older round or start over).
class CheckpointWrites {
 public:
  void record(const Status& written);
  [[nodiscard]] bool resumePossible() const { return !failed_; }

 private:
  bool failed_ = false;
};

// How a stage's estimate is saved and restored (the checkpoint files of checkpoint.h).
struct StageCheckpoint {
  std::function<Status()> restore;  // --resume: reads the files into the estimate (collective); null: nothing to read
  std::function<Status()> save;     // after every round, on rank 0: every file, the first failure returned; null: none
};

// What every stage of a run shares.
struct StageContext {
  const MpiWorld* world = nullptr;                      // null: one process
  std::function<bool()> interrupted;                    // SIGINT/SIGTERM or the caller's stop; null: never
  std::function<void(const DriverProgress&)> progress;  // after every round; null: none
  bool resume = false;                                  // restore the checkpoint before the first round
  CheckpointWrites* checkpoints = nullptr;              // null: no checkpoint written (nor restored)
};

// The stage's own options: its limits and an optional outside stop rule.
struct StageOptions {
  StageLimits limits;
  std::function<bool()> stopRule;  // true = stop (after minPasses)
};

// Runs one stage as above. An error: the limits out of range or a checkpoint that cannot be
// restored (nothing traced).
Result<DriverSummary> runStage(ProgressiveEstimate& estimate, const StageCheckpoint& checkpoint,
                               const StageOptions& options, const StageContext& context);

// The first failure of several checkpoint files written together.
void keepFirstFailure(Status& first, const Status& next);

}  // namespace lampyris::app
