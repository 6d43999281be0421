// Benchmark: the forward tracer's ray segments per second against raw Embree on the
// same triangles in the same run, as the mesh grows from 10³ to 10⁷ triangles, on 1 and 2
// threads; and the bytes per visibility point of the image tracer.
//   tracer — whole photon paths of `lampyris run` (emission, BSDF sampling, offsets, binning)
//            inside a closed mirror sphere (ρ = 0.9, so paths bounce until roulette ends them);
//   raw    — rtcIntersect1 alone on the very rays the tracer's paths are made of (recorded
//            from the same photons beforehand: origin at each vertex, direction to the next),
//            so both do the same BVH work and the ratio is the tracer's overhead alone.
// Run: bench_scaling [MAX_TRIANGLES (1e7)] [PHOTONS (100000)] [profile]
// (`profile`: the tracer alone on one thread at MAX_TRIANGLES, for perf or callgrind.)
// Ranks (1 and 2 under mpirun) are measured through the `lampyris` binary by bench_ranks.sh.
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "../support/raw_embree.h"
#include "lampyris/trace/far_field/forward_tracer.h"
#include "lampyris/trace/path/visibility_points.h"

using namespace lampyris;

namespace {

using namespace lampyris::bench;

// A UV sphere of radius r with about `triangles` triangles, outward winding, smooth normals.
void tessellateSphere(Part& part, double r, long triangles) {
  const long rings = std::max(4L, long(std::sqrt(double(triangles) / 4))),
             sectors = std::max(8L, triangles / (2 * rings));
  part.positions.clear();
  part.normals.clear();
  part.triangles.clear();
  part.positions.push_back({0, 0, r});
  for (long i = 1; i < rings; ++i) {
    const double th = std::numbers::pi * double(i) / double(rings);
    for (long j = 0; j < sectors; ++j) {
      const double ph = 2 * std::numbers::pi * double(j) / double(sectors);
      part.positions.push_back({r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th)});
    }
  }
  part.positions.push_back({0, 0, -r});
  for (const Vec3d& p : part.positions) part.normals.push_back(p / r);
  auto at = [&](long ring, long j) { return uint32_t(1 + (ring - 1) * sectors + (j % sectors)); };
  const uint32_t south = uint32_t(part.positions.size() - 1);
  for (long j = 0; j < sectors; ++j) part.triangles.push_back({0, at(1, j), at(1, j + 1)});
  for (long i = 1; i + 1 < rings; ++i)
    for (long j = 0; j < sectors; ++j) {
      part.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      part.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  for (long j = 0; j < sectors; ++j) part.triangles.push_back({at(rings - 1, j), south, at(rings - 1, j + 1)});
  part.triangleMaterial.assign(part.triangles.size(), part.triangleMaterial.empty() ? 0 : part.triangleMaterial[0]);
}

constexpr int kRepeats = 5;

const char* kScene =
    "version: 1\ngeometry:\n  - {name: shell, shape: {type: sphere, center: [0, 0, 0], radius: 50}, material: al}\n"
    "materials:\n  al: {type: mirror, reflectance: 0.9}\n"
    "sources:\n  - {name: led, position: [3, -2, 1], axis: [0.2, 0.3, 1], emitter_mm: [1, 1], flux_lm: 10, "
    "distribution: lambertian,\n"
    "     spectrum: {peak_nm: 625, fwhm_nm: 18}}\n"
    "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-30, 30, 1], v_deg: [-20, 20, 1]}\n";

}  // namespace

int main(int argc, char** argv) {
  const long maxTriangles = argc > 1 ? long(std::atof(argv[1])) : 10'000'000;
  const long photons = argc > 2 ? std::atol(argv[2]) : 100'000;
  const auto dir = std::filesystem::temp_directory_path() / "lampyris_bench_scaling";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "scene.yaml") << kScene;
  auto loaded = loadScene((dir / "scene.yaml").string());
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().toString().c_str());
    return 2;
  }
  Scene& scene = *loaded;
  if (argc > 3 && std::string(argv[3]) == "profile") {
    tessellateSphere(scene.parts[0], 50, maxTriangles);
    auto embree = EmbreeScene::build(scene);
    if (!embree) return 2;
    FarFieldAccumulator acc(*scene.intensity);
    const ForwardTracer tracer(scene, **embree, acc);
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    const auto t0 = std::chrono::steady_clock::now();
    const ForwardPass pass = tracer.tracePass(1, 1, photons);
    std::printf("%zu triangles: %.4g segments/s\n", scene.parts[0].triangles.size(),
                double(pass.energy.segments) / secondsSince(t0));
    return 0;
  }
  std::printf("bytes per visibility point: sizeof(VisibilityPoint) = %zu\n", sizeof(VisibilityPoint));
  std::printf("closed mirror sphere (rho 0.9), %ld photons per measurement, median of %d alternating repeats\n",
              photons, kRepeats);
  std::printf("%12s %8s %18s %18s %8s %14s\n", "triangles", "threads", "tracer segments/s", "raw Embree rays/s",
              "ratio", "segs/photon");
  for (long n = 1000; n <= maxTriangles; n *= 10) {
    tessellateSphere(scene.parts[0], 50, n);
    auto embree = EmbreeScene::build(scene);
    if (!embree) {
      std::fprintf(stderr, "%s\n", embree.error().toString().c_str());
      return 2;
    }
    const RawEmbree raw(scene);
    FarFieldAccumulator acc(*scene.intensity);
    const ForwardTracer tracer(scene, **embree, acc);
    const std::vector<RecordedRay> rays = recordRays(scene, **embree, 1, photons);
    for (int threads : {1, 2}) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
      const Throughput t = measureThroughput(tracer, raw, rays, photons, kRepeats);
      std::printf(
          "%12zu %8d %18.4g %18.4g %8.3f %14.2f  (%zu rays replayed, %.3f hit, tracer counted %ld; besides Embree "
          "%.0f ns/segment, 70 %% allows %.0f)\n",
          scene.parts[0].triangles.size(), threads, t.tracer, t.raw, t.tracer / t.raw,
          double(t.segments) / double(photons), rays.size(), double(t.hits) / double(rays.size()), t.segments,
          t.besidesEmbreeNs(threads), t.allowedAt70Ns(threads));
      std::fflush(stdout);
    }
  }
  return 0;
}
