#include "lampyris/run/stage_runner.h"

#include <cstdio>
#include <optional>
#include <string>

#include "lampyris/run/mpi_world.h"

namespace lampyris::app {

void CheckpointWrites::record(const Status& written) {
  if (written || failed_) return;
  failed_ = true;
  const std::string what = written.error().toString();
  std::fprintf(stderr, "lampyris: warning: checkpoint not written, --resume will not be possible: %s\n", what.c_str());
}

void keepFirstFailure(Status& first, const Status& next) {
  if (first && !next) first = next;
}

Result<DriverSummary> runStage(ProgressiveEstimate& estimate, const StageCheckpoint& checkpoint,
                               const StageOptions& options, const StageContext& context) {
  LAMPYRIS_TRY(options.limits.validate());
  if (context.resume && context.checkpoints && checkpoint.restore) LAMPYRIS_TRY(checkpoint.restore());
  const bool root = !context.world || context.world->isRoot();
  DriverOptions d;
  d.limits = options.limits;
  d.stopRule = options.stopRule;
  d.interrupted = context.interrupted;
  d.progress = context.progress;
  // Written after every round, atomically: a killed run resumes from its last finished round.
  if (context.checkpoints && checkpoint.save && root)
    d.afterRound = [&] { context.checkpoints->record(checkpoint.save()); };
  std::optional<MpiExchange> exchange;
  if (context.world && context.world->size() > 1) d.exchange = &exchange.emplace(*context.world);
  DriverSummary s = runProgressive(estimate, d);
  if (!s.status) return s.status.error();
  return s;
}

}  // namespace lampyris::app
