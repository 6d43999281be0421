#pragma once
// Runs a scene written inline in a test through the real loader and forward tracer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "lampyris/scene/scene.h"
#include "lampyris/trace/embree_scene.h"
#include "lampyris/trace/far_field_estimate.h"

namespace lampyris::testing {

// A fresh folder per test under the build tree.
inline std::filesystem::path testDir(const std::string& name) {
  const auto d = std::filesystem::path(LAMPYRIS_BINARY_DIR) / "test-output" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string writeText(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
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
  o.minPasses = o.maxPasses = passes;
  o.targetNoise = 1e-9;
  o.maxSeconds = 1e9;
  r.summary = runForwardProgressive(tracer, acc, o);
  r.grid = acc.result();
  r.colourNoise = acc.chromaticityNoise();
  return r;
}

}  // namespace lampyris::testing
