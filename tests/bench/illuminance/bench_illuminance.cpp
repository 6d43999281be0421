// Photon binning against bidirectional receivers on one scene: every receiver traced by each
// method in turn for the same wall time, with the scene's own settings (photons per pass, paths
// per cell, seed); prints per receiver the noise each reached and the ratio of the times they
// need to reach the same noise, (σ_photons² t_photons) / (σ_bidirectional² t_bidirectional),
// measured in this run (no timing anywhere else).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "ceiling_lit.h"
#include "lampyris/trace/receivers/illuminance.h"

using namespace lampyris;

namespace {

struct Outcome {
  std::vector<double> noise, meanLx;  // per receiver
  long passes = 0, photons = 0;
  double seconds = 0;
};

Outcome traceFor(const Scene& scene, const EmbreeScene& embree, ReceiverMethod method, double seconds) {
  std::vector<IlluminanceReceiver> receivers = scene.illuminance;
  for (auto& r : receivers) r.method = method;
  const ReceiverSet rs(receivers);
  const IlluminanceTracer tracer(scene, embree, rs);
  const auto t0 = std::chrono::steady_clock::now();
  IlluminanceEstimate est(tracer, scene.trace.seed, scene.trace.photonsPerPass);
  DriverOptions d;
  d.limits.minPasses = 2;
  d.limits.targetNoise = 0;
  d.limits.maxSeconds = seconds;
  runProgressive(est, d);
  Outcome o;
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (size_t r = 0; r < rs.size(); ++r) {
    o.noise.push_back(est.accumulators()[r].noise());
    o.meanLx.push_back(illuminanceMap(rs, r, est.accumulators()[r]).meanLx);
  }
  o.passes = est.passes();
  o.photons = est.photons();
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10;
  std::string path = argc > 2 ? argv[2] : "";
  if (path.empty()) {
    const auto dir = std::filesystem::temp_directory_path() / "lampyris_bench_illuminance";
    std::filesystem::create_directories(dir);
    path = (dir / "scene.yaml").string();
    std::ofstream(path) << testing::ceilingLitScene(testing::deskReceiver("auto"), "{peak_nm: 555, fwhm_nm: 20}",
                                                    "photons_per_pass: 20000, seed: 21");
  }
  auto scene = loadScene(path);
  if (!scene) return std::fprintf(stderr, "%s\n", scene.error().toString().c_str()), 2;
  auto embree = EmbreeScene::build(*scene);
  if (!embree) return std::fprintf(stderr, "%s\n", embree.error().toString().c_str()), 2;
  std::printf("%s, %.0f s per method (wall, including the pilots)\n", path.c_str(), seconds);
  const Outcome p = traceFor(*scene, **embree, ReceiverMethod::Photons, seconds);
  const Outcome b = traceFor(*scene, **embree, ReceiverMethod::Bidirectional, seconds);
  std::printf(
      "| receiver | method | passes | photons | seconds | mean lx | noise | noise ratio | time ratio for equal noise "
      "|\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (size_t r = 0; r < scene->illuminance.size(); ++r) {
    const char* name = scene->illuminance[r].name.c_str();
    std::printf("| %s | photons | %ld | %.3g | %.1f | %.5g | %.3g %% | 1 | 1 |\n", name, p.passes, double(p.photons),
                p.seconds, p.meanLx[r], 100 * p.noise[r]);
    std::printf("| %s | bidirectional | %ld | %.3g | %.1f | %.5g | %.3g %% | %.3g | %.3g |\n", name, b.passes,
                double(b.photons), b.seconds, b.meanLx[r], 100 * b.noise[r], p.noise[r] / b.noise[r],
                p.noise[r] * p.noise[r] * p.seconds / (b.noise[r] * b.noise[r] * b.seconds));
  }
  return 0;
}
