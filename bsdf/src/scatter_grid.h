#pragma once
// The geometry of a ScatterBlock's grid (private to bsdf/): directions from grid coordinates
// and back, in the frame of wo turned to φo = 0, and bilinear interpolation of the values on
// the grid closed around the full circle of azimuths.
#include <vector>

#include "lampyris/bsdf/measured.h"
#include "lampyris/core/vec.h"

namespace lampyris::detail {

struct ScatterGrid {
  GridFrame frame = GridFrame::Normal;
  bool transmission = false;
  double thetaI = 0;            // radians, nominal incidence of the block
  std::vector<double> polar;    // radians, increasing
  std::vector<double> azimuth;  // radians, increasing, spanning exactly 2π (last = first + 2π)
  std::vector<double> values;   // polar-major
  [[nodiscard]] int np() const { return int(polar.size()); }
  [[nodiscard]] int na() const { return int(azimuth.size()); }
  [[nodiscard]] double at(int i, int j) const { return values[size_t(i) * azimuth.size() + size_t(j)]; }
};

// Closes the azimuths around the circle (mirroring plane-symmetric blocks) and, for Normal
// grids, extends the polar range to [0°, 90°] holding the end values.
ScatterGrid expandBlock(const ScatterBlock& block);

// Direction of grid coordinates for an incidence at polar angle thetaO (radians, φo = 0).
Vec3d gridDirection(const ScatterGrid& g, double thetaO, double polar, double azimuth);
// Grid coordinates of wi (in wo's frame); azimuth in [azimuth[0], azimuth[0] + 2π).
void gridCoordinates(const ScatterGrid& g, double thetaO, const Vec3d& wi, double* polar, double* azimuth);
// Cell (i, j) holding the coordinates, false outside the polar range.
bool gridCell(const ScatterGrid& g, double polar, double azimuth, int* i, int* j);
// Bilinear value at the coordinates; 0 outside the polar range.
double gridValue(const ScatterGrid& g, double polar, double azimuth);
// True when wi lies on the side the grid scatters to (z > 0 reflection, z < 0 transmission).
inline bool onScatterSide(const ScatterGrid& g, const Vec3d& wi) { return g.transmission ? wi.z < 0 : wi.z > 0; }

}  // namespace lampyris::detail
