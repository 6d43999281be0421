// eval() and sample() throughput of each BSDF: items_per_second is calls per second on one
// thread. Directions and random numbers are drawn beforehand so only the BSDF is timed.
#include <benchmark/benchmark.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lampyris/bsdf/fit.h"
#include "lampyris/bsdf/measured.h"
#include "lampyris/bsdf/models.h"
#include "lampyris/core/rng.h"
#include "lampyris/core/sampling.h"

namespace lampyris {
namespace {

const std::string kReal = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/bsdf/";

std::unique_ptr<Bsdf> measured(const std::string& name) {
  auto b = loadMeasuredBsdf(kReal + name);
  return b ? std::move(*b) : nullptr;
}

std::unique_ptr<Bsdf> fitted() {
  FitResult fit;
  fit.model = FitModel::LambertAbg;
  fit.parameters = {{"reflectance", 0.3}, {"A", 0.01}, {"B", 0.001}, {"g", 2.2}};
  return makeFittedBsdf(fit);
}

std::vector<std::pair<double, std::unique_ptr<Bsdf>>> lambertAbg() {
  std::vector<std::pair<double, std::unique_ptr<Bsdf>>> parts;
  parts.emplace_back(1.0, makeLambertReflection(Spectrum::constant(0.3)));
  parts.emplace_back(1.0, makeAbg(0.02, 0.02, 2.0, 0.2));
  return parts;
}

const std::vector<std::pair<std::string, std::function<std::unique_ptr<Bsdf>()>>>& cases() {
  static const std::vector<std::pair<std::string, std::function<std::unique_ptr<Bsdf>()>>> c = {
      {"LambertReflection", [] { return makeLambertReflection(Spectrum::constant(0.8)); }},
      {"LambertTransmission", [] { return makeLambertTransmission(Spectrum::constant(0.8)); }},
      {"Mirror", [] { return makeMirror(Spectrum::constant(0.9)); }},
      {"SmoothDielectric", [] { return makeSmoothDielectric(Spectrum::constant(1.49)); }},
      {"Abg", [] { return makeAbg(0.002, 0.001, 1.5, 0.5); }},
      {"GgxConductor", [] { return makeGgxConductor(0.2, Spectrum::constant(0.9)); }},
      {"GgxDielectricReflection", [] { return makeGgxDielectricReflection(0.2, Spectrum::constant(1.5)); }},
      {"RoughDielectric", [] { return makeRoughDielectric(0.2, Spectrum::constant(1.5)); }},
      {"MixtureLambertAbg", [] { return makeMixture(lambertAbg()); }},
      {"FittedLambertAbg", [] { return fitted(); }},
      {"TabulatedZemax", [] { return measured("test_13_planesymmetric_brdf_zemax.bsdf"); }},
      {"TabulatedGoniometricSpectral", [] { return measured("test_brdf_viewer_2D_data.csv"); }},
      {"KlemsLbnl", [] { return measured("2011-SA1.XML"); }},
  };
  return c;
}

struct Inputs {
  std::vector<Vec3d> wo, wi;
  std::vector<double> u;
};

const Inputs& inputs() {
  static const Inputs in = [] {
    Inputs x;
    Rng rng(42, 0, 0);
    for (int k = 0; k < 4096; ++k) {
      x.wo.push_back(sampleCosineHemisphere(rng.uniform(), rng.uniform()));
      x.wi.push_back(sampleUniformSphere(rng.uniform(), rng.uniform()));
      for (int j = 0; j < 3; ++j) x.u.push_back(rng.uniform());
    }
    return x;
  }();
  return in;
}

void benchEval(benchmark::State& state, const Bsdf* bsdf) {
  const auto& in = inputs();
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(bsdf->eval(in.wo[k], in.wi[k], 550, TransportMode::Importance));
    k = (k + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
}

void benchSample(benchmark::State& state, const Bsdf* bsdf) {
  const auto& in = inputs();
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        bsdf->sample(in.wo[k], 550, in.u[3 * k], in.u[3 * k + 1], in.u[3 * k + 2], TransportMode::Importance));
    k = (k + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace
}  // namespace lampyris

int main(int argc, char** argv) {
  using namespace lampyris;
  std::vector<std::unique_ptr<Bsdf>> keep;
  for (const auto& [name, make] : cases()) {
    auto b = make();
    if (!b) continue;
    benchmark::RegisterBenchmark(("eval/" + name).c_str(), benchEval, b.get());
    benchmark::RegisterBenchmark(("sample/" + name).c_str(), benchSample, b.get());
    keep.push_back(std::move(b));
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
