// Would packet or stream tracing pay? A wavefront
// tracer would hand Embree W paths at a time, segment by segment; this replays the tracer's
// own rays that way, with rtcIntersect1 and with packets of 8 and 16, against rtcIntersect1 in
// path order (what the tracer does). One thread, median of alternating repeats.
//   bench_packets [SCENE (data/samples/red-lens-cup)] [PHOTONS (400000)] [REPEATS (5)] [WIDTH (64)]
#include <tbb/global_control.h>

#include <cstdio>
#include <cstdlib>
#include <functional>

#include "../support/raw_embree.h"

using namespace lampyris;
using namespace lampyris::bench;

int main(int argc, char** argv) {
  const std::string path = benchScenePath(argc, argv, LAMPYRIS_SOURCE_DIR);
  const long photons = argc > 2 ? std::atol(argv[2]) : 400000;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 5;
  const uint32_t width = argc > 4 ? uint32_t(std::atoi(argv[4])) : 64;
  auto loaded = loadBenchScene(path);
  if (!loaded) return 2;
  const Scene* scene = &loaded->scene;
  const EmbreeScene* embree = loaded->embree.get();
  const RawEmbree raw(*scene);
  const std::vector<RecordedRay> paths = recordRays(*scene, *embree, 1, photons);
  const std::vector<RecordedRay> wavefront = wavefrontOrder(paths, width);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
  struct Way {
    const char* name;
    std::function<long()> cast;
    std::vector<double> rates;
    long hits = 0;
  };
  std::vector<Way> ways = {
      {"rtcIntersect1, path order", [&] { return raw.cast(paths); }, {}},
      {"rtcIntersect1, wavefront order", [&] { return raw.cast(wavefront); }, {}},
      {"rtcIntersect8, wavefront order", [&] { return raw.castPackets<8>(wavefront); }, {}},
      {"rtcIntersect16, wavefront order", [&] { return raw.castPackets<16>(wavefront); }, {}},
  };
  for (auto& w : ways) (void)w.cast();  // warm up
  for (int r = 0; r < repeats; ++r)
    for (auto& w : ways) {
      const auto t0 = std::chrono::steady_clock::now();
      w.hits = w.cast();
      w.rates.push_back(double(paths.size()) / secondsSince(t0));
    }
  std::printf("scene %s: %zu rays of %ld photons, wavefront width %u paths, 1 thread, median of %d\n", path.c_str(),
              paths.size(), photons, width, repeats);
  const double base = median(ways[0].rates);
  for (const auto& w : ways)
    std::printf("%-34s %12.4g rays/s  x%.2f  (%ld hits)\n", w.name, median(w.rates), median(w.rates) / base, w.hits);
  return 0;
}
