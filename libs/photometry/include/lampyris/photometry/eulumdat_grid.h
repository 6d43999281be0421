#pragma once
// The run's intensity.ldt (docs/scene-file.md, "Output files"): a far-field grid as an EULUMDAT
// (C-gamma) table.
//
// Orientation: the one every reader of type C tables in Lampyris uses (regulation/measured.h,
// photometric_table.h): gamma = 0 is the lamp's axis, C = 0 points to its right (H > 0) and
// C = 90 to its up (V > 0). For a direction (r, u, a) along right, up, axis:
//   gamma = acos(a),  C = atan2(u, r) in [0, 360).
// A C-gamma lattice does not hold an (H, V) grid's points, so the grid is resampled: each node
// takes the bilinear interpolant of the grid's values between its points (the edge value out to
// the edge of the outer bins), and 0 outside the grid's bins (not computed, as in intensity.ies).
// Along the half-planes C = 0, 90, 180, 270 a node is the direction H = ±gamma, V = 0 or H = 0,
// V = ±gamma (in both conventions), so it falls on a grid point where the grid has one there.
#include <string>

#include "lampyris/core/error.h"
#include "lampyris/photometry/intensity_grid.h"
#include "lampyris/photometry/photometric_table.h"

namespace lampyris {

struct EulumdatLattice {
  double gammaStepDeg = 1, gammaMaxDeg = 90, cStepDeg = 15;
};
// gamma step = half the finer grid step; gamma up to the farthest bin corner from the axis plus one
// step (at most 180); the C step the largest divisor of 360 among 0.5 … 90 deg whose arc at
// min(gamma max, 90) stays within the gamma step.
EulumdatLattice gridLatticeOf(const IntensityGrid& grid);

// The grid's intensity (cd) at (H, V) in its own convention: bilinear between its points,
// clamped to the edge value within its outer bins, 0 outside its bins.
double gridIntensityAt(const IntensityGrid& grid, const HV& at);

// The grid resampled on `lattice` as a type C table, its stated lumens the table's own integral
// (so the EULUMDAT file's cd/klm are of the light in the grid, LORL 100 %).
PhotometricTable typeCTableFromGrid(const IntensityGrid& grid, const EulumdatLattice& lattice);

// The EULUMDAT text of the grid (writeEulumdat of the table above), `title` as luminaire name.
Result<std::string> writeEulumdatOfGrid(const IntensityGrid& grid, const std::string& title,
                                        const std::string& date = "");
// The same written to `path`, whole or not at all (writeFileAtomically).
Status writeEulumdatFileOfGrid(const std::string& path, const IntensityGrid& grid, const std::string& title);

}  // namespace lampyris
