// Throughput of the forward tracer against raw Embree on a lamp scene (the tracer's time
// besides Embree is printed against what a tracer at 70 % of raw Embree would allow). Both
// trace the same triangles in the same run:
//   tracer — whole photon paths of `lampyris run` (emission, BSDF sampling, offsets, binning);
//   raw    — rtcIntersect1 alone on the very rays of those paths (tests/bench/support).
// Reported as segments per second and their ratio, on one thread and on all cores, each the
// median of alternating repeats.
//   bench_forward [SCENE (data/samples/red-lens-cup)] [PHOTONS (400000)] [REPEATS (5)] [profile]
// (`profile`: the tracer alone on one thread, REPEATS passes, for perf or callgrind.)
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <cstdio>
#include <cstdlib>

#include "../support/raw_embree.h"

using namespace lampyris;
using namespace lampyris::bench;

int main(int argc, char** argv) {
  const std::string path = benchScenePath(argc, argv, LAMPYRIS_SOURCE_DIR);
  const long photons = argc > 2 ? std::atol(argv[2]) : 400000;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 5;
  auto loaded = loadBenchScene(path);
  if (!loaded) return 2;
  const Scene* scene = &loaded->scene;
  const EmbreeScene* embree = loaded->embree.get();
  if (argc > 4 && std::string(argv[4]) == "profile") {
    FarFieldAccumulator acc(*scene->intensity);
    const ForwardTracer tracer(*scene, *embree, acc);
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    const auto t0 = std::chrono::steady_clock::now();
    long segments = 0;
    for (int r = 0; r < repeats; ++r) segments += tracer.tracePass(1, r, photons).energy.segments;
    std::printf("tracer alone, 1 thread: %.4g segments/s\n", double(segments) / secondsSince(t0));
    return 0;
  }
  const RawEmbree raw(*scene);
  size_t triangles = 0;
  for (const auto& p : scene->parts) triangles += p.triangles.size();
  FarFieldAccumulator acc(*scene->intensity);
  const ForwardTracer tracer(*scene, *embree, acc);
  const std::vector<RecordedRay> rays = recordRays(*scene, *embree, 1, photons);
  std::printf("scene %s: %zu triangles, %ld photons per measurement, median of %d alternating repeats\n", path.c_str(),
              triangles, photons, repeats);
  std::printf("%-8s %18s %18s %8s\n", "threads", "tracer segments/s", "raw Embree rays/s", "ratio");
  for (int threads : {1, tbb::info::default_concurrency()}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    const Throughput t = measureThroughput(tracer, raw, rays, photons, repeats);
    std::printf(
        "%-8d %18.4g %18.4g %8.3f   (%ld segments, %zu rays replayed, %.2f hit; besides Embree %.0f ns/segment, "
        "70 %% allows %.0f)\n",
        threads, t.tracer, t.raw, t.tracer / t.raw, t.segments, rays.size(), double(t.hits) / double(rays.size()),
        t.besidesEmbreeNs(threads), t.allowedAt70Ns(threads));
  }
  return 0;
}
