#pragma once
// The processes of one run. Under `mpirun -n N` the N ranks share every pass of the far field:
// rank r traces its own contiguous range of the pass's photon chunks (photon i of pass p keeps
// its random stream p·N + i, so the union over ranks is exactly the one-process set), and the
// partial tallies are summed rank after rank in chunk order, which is the order one process
// sums them in: the result is bit-identical for any rank count. Images share out their passes
// instead (rank r traces passes r, r + N, …; every rank adds all of them in pass order).
// Rank 0 takes the stop decisions and writes the files. Launched without mpirun, the run is one rank and MPI is not
// touched. MPI itself stays inside mpi_world.cpp.
#include <string>
#include <vector>

#include "lampyris/trace/forward_tracer.h"

namespace lampyris::app {

class MpiWorld final {
 public:
  // Joins the MPI job on first use when launched by mpirun (finalised at exit); else one rank.
  static const MpiWorld& instance();

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool isRoot() const { return rank_ == 0; }

  // Rank 0's value, on every rank (collective: every rank must call it).
  [[nodiscard]] int broadcast(int value) const;
  [[nodiscard]] double broadcast(double value) const;
  [[nodiscard]] std::string broadcast(const std::string& value) const;
  // Every rank's value, in rank order, on rank 0 (empty elsewhere; collective).
  [[nodiscard]] std::vector<long> gather(long value) const;
  // Every rank's vector, in rank order, on every rank; all vectors of one call have the same
  // length (collective).
  [[nodiscard]] std::vector<std::vector<double>> allGather(const std::vector<double>& mine) const;

  // This rank's share of a pass, summed over all ranks: every rank returns the same bits, the
  // bits ForwardTracer::tracePass gives on one process (collective). Adds the ray segments this
  // rank traced itself to *ownSegments when given (run.json shows the split).
  [[nodiscard]] ForwardPass tracePass(const ForwardTracer& tracer, uint64_t seed, long pass, long photons,
                                      long* ownSegments = nullptr) const;

 private:
  MpiWorld();
  int rank_ = 0, size_ = 1;
};

}  // namespace lampyris::app
