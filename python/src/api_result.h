#pragma once
// The Python Result: one finished (or interrupted) run, its far field and images as traced,
// the options it ran with (for run.json), what it cost (RunTiming); check() against the
// scene's regulation, save() writing the command line's files through its writers.
#include <optional>
#include <string>

#include "api_scene.h"
#include "lampyris/regulation/checker.h"
#include "lampyris/regulation/lamp.h"
#include "lampyris/run/run_pipeline.h"

namespace lampyris::python {

// The regulation to check against: the scene's block, any field overridden when given.
struct CheckArgs {
  double confidence = 0.95;
  std::optional<std::string> standard, function, category, color;
};

class ApiResult final {
 public:
  // `outcome.scene` holds what the files need of the scene (summaryOf), not its parts.
  ApiResult(app::RunOutcome outcome, app::RunOptions options, RunTiming timing)
      : outcome_(std::move(outcome)), options_(std::move(options)), timing_(timing) {}

  [[nodiscard]] const app::RunOutcome& outcome() const { return outcome_; }
  [[nodiscard]] const RunTiming& timing() const { return timing_; }
  [[nodiscard]] const std::string& scenePath() const { return options_.scenePath; }

  [[nodiscard]] regulation::Verdicts check(const CheckArgs& args) const;
  // A `functions:` scene: every function, its failed lamps and the ratios at `confidence`.
  [[nodiscard]] regulation::LampVerdicts checkLamp(double confidence) const;
  // One function against its own regulation.
  [[nodiscard]] regulation::Verdicts checkFunction(size_t function, double confidence) const;
  // Writes into `dir` what `lampyris run` writes (image_<name>.exr/.png, intensity.csv/.ies,
  // run.json) and, with a report, what `evaluate` adds (report.json/.html). report: default
  // when the scene has a regulation and a far field and the run was not interrupted.
  void save(const std::string& dir, std::optional<bool> report);

 private:
  app::RunOutcome outcome_;
  app::RunOptions options_;  // as run, without the callbacks and the BVH
  RunTiming timing_;
};

// The scene without its parts and materials: what run.json, the report and check() read.
Scene summaryOf(const Scene& scene);

}  // namespace lampyris::python
