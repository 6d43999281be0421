#pragma once
// Runs a scene written inline in a test through the real loader and forward tracer.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "lampyris/trace/far_field/far_field_estimate.h"
#include "lampyris/trace/path/embree_scene.h"
#include "scene_files.h"

namespace lampyris::testing {

// A scene written inline with its Embree scene, for tests that walk or render it themselves.
struct LoadedScene {
  Scene scene;
  std::unique_ptr<EmbreeScene> embree;
};

inline LoadedScene loadInline(const std::filesystem::path& dir, const std::string& yaml) {
  auto scene = loadScene(writeText(dir / "scene.yaml", yaml));
  if (!scene) {
    ADD_FAILURE() << scene.error().toString();
    return {};
  }
  LoadedScene out{std::move(*scene), nullptr};
  auto embree = EmbreeScene::build(out.scene);
  if (!embree)
    ADD_FAILURE() << embree.error().toString();
  else
    out.embree = std::move(*embree);
  return out;
}

struct TraceRun {
  Scene scene;
  IntensityGrid grid;
  ProgressiveSummary summary;
  FarFieldAccumulator::ChromaticityNoise colourNoise{};
};

// Loads `yaml` (written to dir/scene.yaml) and traces exactly `passes` passes of `photons`.
inline TraceRun traceScene(const std::filesystem::path& dir, const std::string& yaml, long photons, long passes,
                           uint64_t seed = 1) {
  const std::string path = writeText(dir / "scene.yaml", yaml);
  // A scene that does not load (a missing input file) ends the test with its message: tracing
  // on would dereference the error.
  auto scene = loadScene(path);
  if (!scene) throw std::runtime_error(scene.error().toString());
  TraceRun r{std::move(*scene), {}, {}};
  auto embree = EmbreeScene::build(r.scene);
  if (!embree) throw std::runtime_error(embree.error().toString());
  FarFieldAccumulator acc(*r.scene.intensity);
  ForwardTracer tracer(r.scene, **embree, acc);
  ProgressiveOptions o;
  o.seed = seed;
  o.photonsPerPass = photons;
  o.limits.minPasses = o.limits.maxPasses = passes;
  o.limits.targetNoise = 1e-9;
  o.limits.maxSeconds = 1e9;
  r.summary = runForwardProgressive(tracer, acc, o);
  r.grid = acc.result();
  r.colourNoise = acc.chromaticityNoise();
  return r;
}

}  // namespace lampyris::testing
