#include "api_scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "api_result.h"
#include "errors.h"
#include "lampyris/regulation/checker.h"
#include "lampyris/run/scene_regulation.h"
#include "python_callbacks.h"

namespace lampyris::python {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Takes the scene into a run's outcome, with only the images asked for, and gives it back
// whole when the run ends, however it ends.
class SceneLoan final {
 public:
  SceneLoan(Scene& owner, app::RunOutcome& outcome, bool& running,
            const std::optional<std::vector<std::string>>& images)
      : owner_(owner), outcome_(outcome), running_(running) {
    outcome_.scene = std::move(owner_);
    running_ = true;
    if (!images) return;
    allImages_ = outcome_.scene.images;
    std::vector<ImageDetector> chosen;
    for (const auto& name : *images)
      for (const auto& image : *allImages_)
        if (image.name == name) chosen.push_back(image);
    outcome_.scene.images = std::move(chosen);
  }
  ~SceneLoan() {
    if (allImages_) outcome_.scene.images = std::move(*allImages_);
    owner_ = std::move(outcome_.scene);
    running_ = false;
  }
  SceneLoan(const SceneLoan&) = delete;
  SceneLoan& operator=(const SceneLoan&) = delete;

 private:
  Scene& owner_;
  app::RunOutcome& outcome_;
  bool& running_;
  std::optional<std::vector<ImageDetector>> allImages_;
};

void requireImages(const Scene& scene, const std::optional<std::vector<std::string>>& names) {
  if (!names) return;
  std::string all;
  for (const auto& image : scene.images) all += (all.empty() ? "" : ", ") + image.name;
  for (const auto& name : *names)
    if (std::none_of(scene.images.begin(), scene.images.end(), [&](const ImageDetector& i) { return i.name == name; }))
      raiseInputError("run: found image '" + name + "', expected one of the scene's images (" +
                      (all.empty() ? "none" : all) + ")");
}

}  // namespace

std::shared_ptr<ApiScene> ApiScene::load(const std::string& path) {
  auto s = std::make_shared<ApiScene>();
  const auto t0 = std::chrono::steady_clock::now();
  Result<Scene> scene = Error{};
  {
    py::gil_scoped_release release;  // a STEP import takes a while
    scene = loadScene(path);
  }
  s->scene_ = valueOrRaise(std::move(scene));
  s->path_ = path;
  s->loadSeconds_ = secondsSince(t0);
  s->pending_.imports = 1;
  s->pending_.importSeconds = s->loadSeconds_;
  return s;
}

Scene& ApiScene::scene() {
  if (running_)
    throw std::runtime_error("the scene is being traced: edit it between runs, not from a progress callback");
  return scene_;
}

void ApiScene::recordEdit(const std::string& key, const std::string& value) { edits_[key] = value; }

std::vector<std::string> ApiScene::edits() const {
  std::vector<std::string> out;
  for (const auto& [key, value] : edits_) out.push_back(key + " = " + value);
  return out;
}

void ApiScene::buildBvhIfStale() {
  if (embree_ && !bvhStale_) return;
  const auto t0 = std::chrono::steady_clock::now();
  embree_.reset();
  Result<std::unique_ptr<EmbreeScene>> built = Error{};
  {
    py::gil_scoped_release release;
    built = EmbreeScene::build(scene_);
  }
  embree_ = valueOrRaise(std::move(built));
  bvhStale_ = false;
  ++pending_.bvhBuilds;
  pending_.bvhSeconds += secondsSince(t0);
}

app::RunOptions ApiScene::optionsFor(const RunArgs& a) const {
  if (a.maxSeconds && !(*a.maxSeconds > 0 && std::isfinite(*a.maxSeconds)))
    raiseInputError("run: found max_seconds " + std::to_string(*a.maxSeconds) + ", expected a positive time");
  if (a.targetNoise && !(*a.targetNoise > 0 && *a.targetNoise < 1))
    raiseInputError("run: found target_noise " + std::to_string(*a.targetNoise) +
                    ", expected a relative error in (0, 1)");
  if (a.threads < 0 || a.threads > 65536)
    raiseInputError("run: found threads " + std::to_string(a.threads) + ", expected 0 (every core) … 65536");
  app::RunOptions o;
  o.scenePath = path_;
  o.writeFiles = false;
  o.maxSeconds = a.maxSeconds;
  o.targetNoise = a.targetNoise;
  o.seed = a.seed;
  if (a.threads > 0) o.threads = a.threads;
  o.sceneEdits = edits();
  if (a.stopWhenDecided) {
    auto reg = valueOrRaise(app::regulationOf(scene_));
    throwIfError(app::gridCoversRegulation(scene_, reg));
    o.stopRule = regulation::makeStopRule(reg);
  }
  return o;
}

std::shared_ptr<ApiResult> ApiScene::run(const RunArgs& a) {
  requireImages(scene(), a.images);  // scene(): not from inside a run
  app::RunOptions o = optionsFor(a);
  buildBvhIfStale();
  o.embree = embree_.get();
  PythonCallbacks callbacks(a.progress);
  o.interrupted = callbacks.interrupted();
  o.progress = callbacks.progress();
  app::RunOutcome outcome;
  Status status;
  const auto t0 = std::chrono::steady_clock::now();
  {
    SceneLoan loan(scene_, outcome, running_, a.images);
    py::gil_scoped_release release;
    status = app::runSceneInto(outcome, o);
  }
  RunTiming timing = pending_;
  timing.traceSeconds = secondsSince(t0);
  pending_ = {};
  callbacks.raiseOtherError();
  throwIfError(status);
  outcome.scene = summaryOf(scene_);
  const std::string where = outcome.interruptedIn;
  app::RunOptions kept = o;
  kept.embree = nullptr;
  kept.interrupted = nullptr;
  kept.progress = nullptr;
  kept.stopRule = nullptr;
  auto result = std::make_shared<ApiResult>(std::move(outcome), std::move(kept), timing);
  if (callbacks.keyboardInterrupt())
    raiseInterrupted(where.empty() ? "interrupted after the run's last pass; the result is complete (.result)"
                                   : "interrupted in " + where + "; the result so far is in .result",
                     py::cast(result));
  return result;
}

}  // namespace lampyris::python
