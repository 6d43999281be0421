#pragma once
// The processes of one run. Under `mpirun -n N` the N ranks share out the passes of every
// estimate (far field and images alike): in each round rank r traces one pass, and MpiExchange
// gives every rank all of them, added in pass order (the progressive driver, progressive.h), so
// the result is bit-identical for any rank count. Rank 0 writes the files. Launched without
// mpirun, the run is one rank and MPI is not touched. MPI itself stays inside mpi_world.cpp.
#include <string>
#include <vector>

#include "lampyris/trace/path/progressive.h"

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

 private:
  MpiWorld();
  int rank_ = 0, size_ = 1;
};

// The driver's PassExchange over the MPI world: each rank's RoundShare as one vector of
// numbers (its flags, clock, photons, then the pass's values, padded to the longest).
class MpiExchange final : public PassExchange {
 public:
  explicit MpiExchange(const MpiWorld& world) : world_(world) {}
  [[nodiscard]] int rank() const override { return world_.rank(); }
  [[nodiscard]] int ranks() const override { return world_.size(); }
  [[nodiscard]] std::vector<RoundShare> allGather(const RoundShare& mine) const override;

 private:
  const MpiWorld& world_;
};

}  // namespace lampyris::app
