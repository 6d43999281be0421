#pragma once
// The baseline of the throughput benchmarks: raw Embree on the very rays the tracer's photon
// paths are made of. The rays are recorded from the same photons first (origin at each
// vertex, direction to the next, or off to infinity when the photon escapes); the raw side
// then casts each with rtcIntersect1 on its own scene of the same float triangles, built with
// the same flags, and does nothing else. Tracer and raw do the same BVH work, so their ratio
// is the tracer's overhead alone.
#include <embree3/rtcore.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "lampyris/core/rng.h"
#include "lampyris/trace/far_field/forward_tracer.h"
#include "lampyris/trace/lights/light.h"
#include "lampyris/trace/path/photon_walk.h"

namespace lampyris::bench {

inline double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// A bench's scene and its Embree scene, or a message on stderr and nothing.
struct BenchScene {
  Scene scene;
  std::unique_ptr<EmbreeScene> embree;
};
inline std::optional<BenchScene> loadBenchScene(const std::string& path) {
  auto scene = loadScene(path);
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.error().toString().c_str());
    return std::nullopt;
  }
  auto embree = EmbreeScene::build(*scene);
  if (!embree) {
    std::fprintf(stderr, "%s\n", embree.error().toString().c_str());
    return std::nullopt;
  }
  return BenchScene{std::move(*scene), std::move(*embree)};
}

// The scene named by a bench's first argument, the red-lens-cup sample by default.
inline std::string benchScenePath(int argc, char** argv, const char* sourceDir) {
  return argc > 1 ? argv[1] : std::string(sourceDir) + "/data/samples/red-lens-cup/scene.yaml";
}

struct RecordedRay {
  Vec3f o, d;
  uint32_t photon = 0, segment = 0;  // which path, and its how-manieth ray
};

class RawEmbree final {
 public:
  explicit RawEmbree(const Scene& s) {
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    for (const Part& p : s.parts) {
      RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 12, p.positions.size()));
      auto* i = static_cast<unsigned*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, p.triangles.size()));
      for (size_t k = 0; k < p.positions.size(); ++k) {
        v[3 * k] = float(p.positions[k].x);
        v[3 * k + 1] = float(p.positions[k].y);
        v[3 * k + 2] = float(p.positions[k].z);
      }
      for (size_t k = 0; k < p.triangles.size(); ++k)
        for (int c = 0; c < 3; ++c) i[3 * k + size_t(c)] = p.triangles[k][size_t(c)];
      rtcCommitGeometry(g);
      rtcAttachGeometry(scene_, g);
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene_);
  }
  ~RawEmbree() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  RawEmbree(const RawEmbree&) = delete;
  RawEmbree& operator=(const RawEmbree&) = delete;

  // Casts every recorded ray once (starting just clear of the vertex it leaves), in chunks of
  // 4096 over the TBB threads as the tracer splits its photons; returns the hits.
  // The same rays in packets of K (8 or 16, rtcIntersect8/16) on one thread, in the order
  // given: what packet tracing would gain if the tracer fed Embree K paths at a time.
  template <int K>
  [[nodiscard]] long castPackets(const std::vector<RecordedRay>& rays) const {
    using Packet = std::conditional_t<K == 8, RTCRayHit8, RTCRayHit16>;
    long hits = 0;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (size_t k = 0; k < rays.size(); k += K) {
      alignas(64) int valid[K];
      Packet rh;
      for (int j = 0; j < K; ++j) {
        const size_t i = std::min(k + size_t(j), rays.size() - 1);
        valid[j] = k + size_t(j) < rays.size() ? -1 : 0;
        rh.ray.org_x[j] = rays[i].o.x;
        rh.ray.org_y[j] = rays[i].o.y;
        rh.ray.org_z[j] = rays[i].o.z;
        rh.ray.dir_x[j] = rays[i].d.x;
        rh.ray.dir_y[j] = rays[i].d.y;
        rh.ray.dir_z[j] = rays[i].d.z;
        rh.ray.tnear[j] = 1e-3f;
        rh.ray.tfar[j] = INFINITY;
        rh.ray.mask[j] = ~0u;
        rh.ray.time[j] = 0;
        rh.ray.flags[j] = 0;
        rh.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
      }
      if constexpr (K == 8)
        rtcIntersect8(valid, scene_, &ctx, &rh);
      else
        rtcIntersect16(valid, scene_, &ctx, &rh);
      for (int j = 0; j < K; ++j) hits += valid[j] && rh.hit.geomID[j] != RTC_INVALID_GEOMETRY_ID;
    }
    return hits;
  }

  [[nodiscard]] long cast(const std::vector<RecordedRay>& rays) const {
    std::atomic<long> hits{0};
    const long n = long(rays.size());
    tbb::parallel_for(0L, (n + 4095) / 4096, [&](long chunk) {
      long local = 0;
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      for (long k = chunk * 4096; k < std::min(n, (chunk + 1) * 4096); ++k) {
        const RecordedRay& r = rays[size_t(k)];
        RTCRayHit rh{};
        rh.ray.org_x = r.o.x;
        rh.ray.org_y = r.o.y;
        rh.ray.org_z = r.o.z;
        rh.ray.dir_x = r.d.x;
        rh.ray.dir_y = r.d.y;
        rh.ray.dir_z = r.d.z;
        rh.ray.tnear = 1e-3f;
        rh.ray.tfar = INFINITY;
        rh.ray.mask = ~0u;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene_, &ctx, &rh);
        local += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      }
      hits += local;
    });
    return hits;
  }

 private:
  RTCDevice device_ = rtcNewDevice(nullptr);
  RTCScene scene_ = rtcNewScene(device_);
};

// Records the segments of photon paths.
struct RayRecorder {
  std::vector<RecordedRay>& rays;
  Vec3d last;
  uint32_t photon = 0, segment = 0;
  void onEscape(const Vec3d& dir, double) { rays.push_back({Vec3f(last), Vec3f(dir), photon, segment++}); }
  void onSurface(const SurfaceHit& h, const Vec3d&, double, int) {
    rays.push_back({Vec3f(last), Vec3f(normalize(h.p - last)), photon, segment++});
    last = h.p;
  }
  void onMediumScatter(const Vec3d& p, const Vec3d&, double, uint32_t) { last = p; }
  void onEnd(PhotonEnd, double) {}
};

// The rays of photons 0 … photons−1 of pass `pass` with seed 1, as ForwardTracer::tracePass
// walks them.
inline std::vector<RecordedRay> recordRays(const Scene& scene, const EmbreeScene& embree, long pass, long photons) {
  const LightSampler lights(scene);
  WalkSettings ws;
  ws.maxBounces = scene.trace.maxBounces;
  std::vector<RecordedRay> rays;
  for (long i = 0; i < photons; ++i) {
    Rng rng(1, kForwardStream, uint64_t(pass) * uint64_t(photons) + uint64_t(i));
    const PhotonSample ph = lights.sampleLe(rng, double(photons));
    RayRecorder rec{rays, ph.origin, uint32_t(i)};
    walkPhoton(scene, embree, rng, ph.origin, ph.direction, ph.nm, ws, rec);
  }
  return rays;
}

// The rays as a wavefront tracer would cast them: `width` paths at a time, all their first
// segments, then all their second ones, and so on.
inline std::vector<RecordedRay> wavefrontOrder(std::vector<RecordedRay> rays, uint32_t width) {
  std::stable_sort(rays.begin(), rays.end(), [width](const RecordedRay& a, const RecordedRay& b) {
    const uint32_t ga = a.photon / width, gb = b.photon / width;
    return ga != gb ? ga < gb : a.segment < b.segment;
  });
  return rays;
}

struct Throughput {
  double tracer = 0, raw = 0;  // segments (rays) per second, medians
  long segments = 0, hits = 0;
  // Time per segment the tracer spends besides Embree's, and what the 70 % target leaves for
  // it, in ns of one thread (threads: how many ran).
  [[nodiscard]] double besidesEmbreeNs(int threads) const { return (1 / tracer - 1 / raw) * 1e9 * threads; }
  [[nodiscard]] double allowedAt70Ns(int threads) const { return (1 / (0.7 * raw) - 1 / raw) * 1e9 * threads; }
};

// Tracer and raw alternate, `repeats` times each, on the TBB threads allowed now; the median
// of each is reported, so a burst of load on the machine shifts one repeat, not the ratio.
inline Throughput measureThroughput(const ForwardTracer& tracer, const RawEmbree& raw,
                                    const std::vector<RecordedRay>& rays, long photons, int repeats) {
  (void)tracer.tracePass(1, 0, photons / 10);  // warm up (caches, TBB workers)
  (void)raw.cast(rays);
  std::vector<double> tracerRates, rawRates;
  Throughput out;
  for (int r = 0; r < repeats; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    const ForwardPass pass = tracer.tracePass(1, 1, photons);
    tracerRates.push_back(double(pass.energy.segments) / secondsSince(t0));
    out.segments = pass.energy.segments;
    t0 = std::chrono::steady_clock::now();
    out.hits = raw.cast(rays);
    rawRates.push_back(double(rays.size()) / secondsSince(t0));
  }
  out.tracer = median(tracerRates);
  out.raw = median(rawRates);
  return out;
}

}  // namespace lampyris::bench
