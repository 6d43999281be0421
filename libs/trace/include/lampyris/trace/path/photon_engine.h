#pragma once
// The photon-pass engine: every photon pass of every estimate (far field, per-source tallies,
// receivers, part irradiance, the bidirectional gather, forward images, the pilots) runs here.
// It owns the chunking, the random streams, the emission, the walk, the ray counts and the
// ordered reduction; an estimate brings a detector (PhotonDetector) that says what a photon
// leaves behind. Several detectors share one pass: each photon walks once and every
// detector's visitor sees it (FanOutVisitor), so a scene with a far field and receivers traces
// its photons once.
//
// Photon i of pass p draws from the stream (seed, stream, p·N + i) whatever thread traces it;
// chunks of `chunkPhotons` run in parallel and are reduced in chunk order, so a pass is
// bit-identical for any thread count and whichever process traces it. With chunksInFlight > 0
// the chunks run that many at a time (each round reduced before the next starts), bounding the
// memory of detectors whose photons leave many deposits.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <concepts>
#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

#include "lampyris/trace/lights/light.h"
#include "lampyris/trace/path/embree_scene.h"
#include "lampyris/trace/path/fan_out_visitor.h"
#include "lampyris/trace/path/photon_walk.h"

namespace lampyris {

// Every kBatchPhotons photons of a chunk are a batch of the pass's noise estimate
// (batch_moments.h); chunks are whole batches.
constexpr long kBatchPhotons = 256;
constexpr long kForwardChunk = 4096;
static_assert(kForwardChunk % kBatchPhotons == 0, "batches must not straddle chunks");

// The photons of batch b of a chunk of `chunkPhotons` cut into `batches` (endBatch's calls): the
// last one holds the rest.
constexpr long batchPhotons(size_t b, size_t batches, long chunkPhotons) {
  return b + 1 < batches ? kBatchPhotons : chunkPhotons - long(b) * kBatchPhotons;
}

struct PhotonPassSpec {
  uint64_t seed = 1, stream = 0;
  long pass = 0, photons = 0;
  long chunkPhotons = kForwardChunk;
  long chunksInFlight = 0;                              // 0: every chunk at once
  const std::vector<DirectionGuide>* guides = nullptr;  // one per light; null: unguided photons
};

// What the engine tells a detector of the chunk it reduces.
struct ChunkInfo {
  long index = 0, firstPhoton = 0, photons = 0;
  long rays = 0;  // rays the chunk's walks cast
};

// The contract of a detector. Chunk: one chunk's tallies, filled by one thread.
//   newChunk()            empty tallies for a chunk
//   visitor(chunk, ph)    the walk's visitor for photon ph (photon_walk.h lists its calls)
//   reduce(chunk, info)   the chunks in chunk order, on one thread
// optional: endPhoton(chunk, visitor, ph) after each walk; endBatch(chunk) after every
// kBatchPhotons photons of a chunk and after its last.
template <typename D>
concept PhotonDetector = requires(D& d, const D& cd, typename D::Chunk& c, const PhotonSample& ph, const ChunkInfo& i) {
  { cd.newChunk() } -> std::same_as<typename D::Chunk>;
  { cd.visitor(c, ph) } -> PhotonVisitor;
  d.reduce(c, i);
};

class PhotonEngine final {
 public:
  PhotonEngine(const Scene& scene, const EmbreeScene& embree, const LightSampler& lights, const WalkSettings& walk)
      : scene_(scene), embree_(embree), lights_(lights), walk_(walk) {}
  [[nodiscard]] const LightSampler& lights() const { return lights_; }

  template <PhotonDetector... D>
  void trace(const PhotonPassSpec& spec, D&... detectors) const {
    const long chunks = (spec.photons + spec.chunkPhotons - 1) / spec.chunkPhotons;
    const long inFlight = spec.chunksInFlight > 0 ? std::min(spec.chunksInFlight, chunks) : chunks;
    std::vector<std::tuple<typename D::Chunk...>> slots;
    std::vector<ChunkInfo> infos(size_t(std::max(0L, inFlight)));
    for (long first = 0; first < chunks; first += inFlight) {
      const long round = std::min(inFlight, chunks - first);
      slots.clear();
      for (long b = 0; b < round; ++b) slots.emplace_back(detectors.newChunk()...);
      tbb::parallel_for(0L, round, [&](long b) {
        ChunkInfo& info = infos[size_t(b)];
        info.index = first + b;
        info.firstPhoton = info.index * spec.chunkPhotons;
        info.photons = std::min(spec.chunkPhotons, spec.photons - info.firstPhoton);
        const long raysBefore = EmbreeScene::raysCastOnThisThread();
        traceChunk(spec, info, slots[size_t(b)], std::index_sequence_for<D...>{}, detectors...);
        info.rays = EmbreeScene::raysCastOnThisThread() - raysBefore;
      });
      for (long b = 0; b < round; ++b)  // chunk order: the sums do not depend on the threads
        reduceChunk(slots[size_t(b)], infos[size_t(b)], std::index_sequence_for<D...>{}, detectors...);
    }
  }

 private:
  template <typename Chunks, size_t... I, typename... D>
  void traceChunk(const PhotonPassSpec& spec, const ChunkInfo& info, Chunks& chunks, std::index_sequence<I...>,
                  const D&... detectors) const {
    for (long i = 0; i < info.photons; ++i) {
      Rng rng(spec.seed, spec.stream, uint64_t(spec.pass) * uint64_t(spec.photons) + uint64_t(info.firstPhoton + i));
      const PhotonSample ph = lights_.sampleLe(rng, double(spec.photons), spec.guides);
      auto visitors = std::tuple{detectors.visitor(std::get<I>(chunks), ph)...};
      if constexpr (sizeof...(D) == 1) {
        walkPhoton(scene_, embree_, rng, ph.origin, ph.direction, ph.nm, walk_, std::get<0>(visitors));
      } else {
        FanOutVisitor fan{std::get<I>(visitors)...};
        walkPhoton(scene_, embree_, rng, ph.origin, ph.direction, ph.nm, walk_, fan);
      }
      (endPhoton(detectors, std::get<I>(chunks), std::get<I>(visitors), ph), ...);
      if ((i + 1) % kBatchPhotons == 0 || i + 1 == info.photons) (endBatch(detectors, std::get<I>(chunks)), ...);
    }
  }
  template <typename Chunks, size_t... I, typename... D>
  static void reduceChunk(Chunks& chunks, const ChunkInfo& info, std::index_sequence<I...>, D&... detectors) {
    (detectors.reduce(std::get<I>(chunks), info), ...);
  }
  template <typename D, typename C, typename V>
  static void endPhoton(const D& d, C& chunk, V& visitor, const PhotonSample& ph) {
    if constexpr (requires { d.endPhoton(chunk, visitor, ph); }) d.endPhoton(chunk, visitor, ph);
  }
  template <typename D, typename C>
  static void endBatch(const D& d, C& chunk) {
    if constexpr (requires { d.endBatch(chunk); }) d.endBatch(chunk);
  }

  const Scene& scene_;
  const EmbreeScene& embree_;
  const LightSampler& lights_;
  WalkSettings walk_;
};

}  // namespace lampyris
