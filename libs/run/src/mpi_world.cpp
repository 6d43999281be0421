#include "lampyris/run/mpi_world.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#ifdef LAMPYRIS_HAVE_MPI
#include <mpi.h>
#endif

namespace lampyris::app {

namespace {

#ifdef LAMPYRIS_HAVE_MPI
// mpirun (Open MPI), PMI launchers (MPICH, Slurm) and PMIx say so in the environment; a plain
// start has none of them and stays out of MPI altogether (no singleton start-up cost).
bool launchedByMpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

std::atomic<bool> gJoinedMpi{false};

extern "C" void finalizeMpi() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

#endif

}  // namespace

#ifdef LAMPYRIS_HAVE_MPI
// LeakSanitizer's hook (sanitizer builds; an unused symbol otherwise): Open MPI's plugins keep
// allocations past MPI_Finalize and are unloaded before the leak check, so their reports name
// no library a suppression could match. A process that joined an MPI job skips the leak
// check; every other run, the MPI-free one included, keeps it.
extern "C" __attribute__((visibility("default"), used)) int __lsan_is_turned_off() { return gJoinedMpi ? 1 : 0; }
#endif

MpiWorld::MpiWorld() {
#ifdef LAMPYRIS_HAVE_MPI
  if (!launchedByMpirun()) return;
  int provided = 0;
  // Only the main thread calls MPI; oneTBB's workers never do.
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) return;
  std::atexit(finalizeMpi);
  gJoinedMpi = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  // Rank 0 speaks for the job: the others' summaries would repeat it line for line.
  if (rank_ != 0 && !std::freopen("/dev/null", "w", stdout))
    std::fprintf(stderr, "lampyris: rank %d: cannot silence stdout\n", rank_);
#endif
}

const MpiWorld& MpiWorld::instance() {
  static const MpiWorld world;
  return world;
}

int MpiWorld::broadcast(int value) const {
#ifdef LAMPYRIS_HAVE_MPI
  if (size_ > 1) MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
#endif
  return value;
}

double MpiWorld::broadcast(double value) const {
#ifdef LAMPYRIS_HAVE_MPI
  if (size_ > 1) MPI_Bcast(&value, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
#endif
  return value;
}

std::string MpiWorld::broadcast(const std::string& value) const {
#ifdef LAMPYRIS_HAVE_MPI
  if (size_ > 1) {
    unsigned long long n = value.size();
    MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    std::string out = rank_ == 0 ? value : std::string(size_t(n), '\0');
    // In pieces: an MPI count is an int.
    constexpr size_t kPiece = size_t(1) << 30;
    for (size_t at = 0; at < out.size(); at += kPiece)
      MPI_Bcast(out.data() + at, int(std::min(kPiece, out.size() - at)), MPI_BYTE, 0, MPI_COMM_WORLD);
    return out;
  }
#endif
  return value;
}

std::vector<long> MpiWorld::gather(long value) const {
  std::vector<long> all(rank_ == 0 ? size_t(size_) : 0);
#ifdef LAMPYRIS_HAVE_MPI
  if (size_ > 1) {
    MPI_Gather(&value, 1, MPI_LONG, all.data(), 1, MPI_LONG, 0, MPI_COMM_WORLD);
    return all;
  }
#endif
  if (rank_ == 0) all[0] = value;
  return all;
}

std::vector<std::vector<double>> MpiWorld::allGather(const std::vector<double>& mine) const {
  std::vector<std::vector<double>> all(static_cast<size_t>(size_));
#ifdef LAMPYRIS_HAVE_MPI
  if (size_ > 1) {
    // In pieces of at most 2^27 doubles: MPI counts are int.
    constexpr size_t kPiece = size_t(1) << 27;
    std::vector<double> piece;
    for (auto& v : all) v.resize(mine.size());
    size_t at = 0;
    do {
      const size_t n = std::min(kPiece, mine.size() - at);
      piece.resize(n * size_t(size_));
      MPI_Allgather(mine.data() + at, int(n), MPI_DOUBLE, piece.data(), int(n), MPI_DOUBLE, MPI_COMM_WORLD);
      for (size_t r = 0; r < all.size(); ++r) std::copy_n(piece.data() + r * n, n, all[r].data() + at);
      at += n;
    } while (at < mine.size());
    return all;
  }
#endif
  all[0] = mine;
  return all;
}

std::vector<RoundShare> MpiExchange::allGather(const RoundShare& mine) const {
  constexpr size_t kHeader = 5;  // traced, seconds, interrupted, photons, value count
  double longest = double(mine.pass.values.size());
  for (const auto& v : world_.allGather({longest})) longest = std::max(longest, v[0]);
  std::vector<double> packed(kHeader + size_t(longest), 0.0);
  packed[0] = mine.traced ? 1 : 0;
  packed[1] = mine.seconds;
  packed[2] = mine.interrupted ? 1 : 0;
  packed[3] = double(mine.pass.photons);
  packed[4] = double(mine.pass.values.size());
  std::copy(mine.pass.values.begin(), mine.pass.values.end(), packed.begin() + kHeader);
  std::vector<RoundShare> all;
  for (const auto& theirs : world_.allGather(packed)) {
    RoundShare r;
    r.traced = theirs[0] != 0;
    r.seconds = theirs[1];
    r.interrupted = theirs[2] != 0;
    r.pass.photons = long(theirs[3]);
    r.pass.values.assign(theirs.begin() + kHeader, theirs.begin() + long(kHeader + size_t(theirs[4])));
    all.push_back(std::move(r));
  }
  return all;
}

}  // namespace lampyris::app
