#pragma once
// The optics of the faceted reflector (docs/design.md, "Faceted reflector"), apart from any
// B-rep: the facet grid over the aperture and each facet's height field, integrated from the
// normal that reflects a point source at the focus into the facet's spread. Everything here is
// in the source's local frame: origin at the focus, x along right, y along up, z along the axis.
#include <vector>

#include "lampyris/cad/generate.h"
#include "lampyris/core/error.h"
#include "lampyris/core/vec.h"

namespace lampyris::cad::detail {

// One cell of the facet grid as seen along the axis, with the spread and aim of its facet.
struct FacetCell {
  int column = 0, row = 0;  // row 0 is the top row (+y), column 0 the leftmost (−x)
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  AnglePair spreadDeg, aimDeg;
  [[nodiscard]] double centerX() const { return 0.5 * (x0 + x1); }
  [[nodiscard]] double centerY() const { return 0.5 * (y0 + y1); }
};

// The grid over the aperture's bounding rectangle (for a round aperture the square around the
// disk), row by row from the top, each row from −x to +x: the spec's facet order. Cells of a
// round aperture that lie wholly outside the disk are left out.
std::vector<FacetCell> facetCells(const ReflectorSpec& spec);

// The base paraboloid's height at (x, y): z = r²/(4f) − f.
double paraboloidHeight(double focalMm, double x, double y);

// The facet's designed outgoing direction (unit) at cell coordinates (s, t) ∈ [−1, 1]²: the
// vertical_polar direction of (H, V) = aim + (s·H/2, t·V/2), the "uncrossed" facet (its +x edge
// sends light toward +H, its +y edge toward +V).
Vec3d designedDirection(const FacetCell& cell, double s, double t);

// The facet's heights z(x, y) on an n × n grid over its cell, z[i + n·j] at
// x = x0 + i·(x1 − x0)/(n − 1), y = y0 + j·(y1 − y0)/(n − 1). The centre lies on the base
// paraboloid; the slopes follow the mirror normal n ∝ d_out − d_in. The slopes are integrated
// from the centre (RK4, x then y and y then x, averaged), then the heights are made the
// least-squares surface of the slopes, re-solved as the slopes move with the heights: the field
// is close to, not exactly, a gradient. Fails where the normal would turn across the axis (a
// facet that cannot be a height field over the aperture). `n` is odd.
struct FacetHeights {
  int n = 0;
  std::vector<double> z;
  [[nodiscard]] double at(int i, int j) const { return z[size_t(i) + size_t(n) * size_t(j)]; }
};
Result<FacetHeights> integrateFacet(const FacetCell& cell, double focalMm, int n);

}  // namespace lampyris::cad::detail
