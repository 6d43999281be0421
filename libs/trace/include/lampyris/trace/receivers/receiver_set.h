#pragma once
// The illuminance receivers' cells in one flat array: receiver after receiver, each row-major
// from its top-left cell (toward −right and +up), and where a photon flight crosses them. Each
// receiver has its method resolved: `auto` counts as photons here (the illuminance stage
// resolves it first, chooseReceiverMethods in illuminance.h). Photon binning counts every
// flight that crosses a photon receiver; a bidirectional receiver is traced from its cells
// (receiver_camera_pass.h) and takes from the photons only those that reach it through
// specular surfaces alone (photon_gather.h).
#include <vector>

#include "lampyris/scene/scene.h"

namespace lampyris {

class ReceiverSet final {
 public:
  explicit ReceiverSet(const std::vector<IlluminanceReceiver>& receivers);
  [[nodiscard]] size_t size() const { return receivers_.size(); }
  [[nodiscard]] const IlluminanceReceiver& receiver(size_t r) const { return receivers_[r]; }
  [[nodiscard]] size_t firstCell(size_t r) const { return first_[r]; }
  [[nodiscard]] size_t cellCount() const { return first_.back(); }
  [[nodiscard]] size_t cellsOf(size_t r) const { return first_[r + 1] - first_[r]; }
  [[nodiscard]] double cellAreaM2(size_t r) const;
  // Photons or Bidirectional (never Auto).
  [[nodiscard]] ReceiverMethod method(size_t r) const { return methods_[r]; }
  [[nodiscard]] bool binned(size_t r) const { return methods_[r] == ReceiverMethod::Photons; }
  [[nodiscard]] bool anyBinned() const;
  // The flat index of the cell of receiver r that [o, o + lengthMm·dir) crosses toward the
  // receiver's front (lengthMm may be INFINITY); −1 when it does not.
  [[nodiscard]] long crossing(size_t r, const Vec3d& o, const Vec3d& dir, double lengthMm) const;
  // The centre of cell `cell` (within receiver r) relative to the receiver's centre: along
  // right (x) and up (y), mm.
  [[nodiscard]] Vec2d cellCentreMm(size_t r, size_t cell) const;

 private:
  std::vector<IlluminanceReceiver> receivers_;
  std::vector<ReceiverMethod> methods_;
  std::vector<size_t> first_;  // size() + 1 entries
};

}  // namespace lampyris
