// The faceted reflector's optics: the facet grid and each facet's height field from its mirror
// normals (reflector_facets.h).
#include "reflector_facets.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace lampyris::cad::detail {

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr int kStepsPerInterval = 8;  // RK4 steps between neighbouring grid points

const AnglePair& facetValue(const std::vector<AnglePair>& list, size_t index) {
  return list.size() == 1 ? list[0] : list[index];
}

// Whether any point of the cell lies inside the disk of radius r about the axis.
bool cellMeetsDisk(const FacetCell& c, double r) {
  const double x = std::clamp(0.0, c.x0, c.x1), y = std::clamp(0.0, c.y0, c.y1);
  return x * x + y * y < r * r;
}

// The slopes (dz/dx, dz/dy) of a mirror at p that reflects the ray from the focus (the
// origin) into the facet's designed direction; nullopt where that normal turns across the axis.
std::optional<Vec2d> mirrorSlope(const FacetCell& c, const Vec3d& p) {
  const double s = (p.x - c.centerX()) / (0.5 * (c.x1 - c.x0));
  const double t = (p.y - c.centerY()) / (0.5 * (c.y1 - c.y0));
  const Vec3d normal = designedDirection(c, s, t) - normalize(p);
  if (!(normal.z > 1e-3 * length(normal))) return std::nullopt;
  return Vec2d{-normal.x / normal.z, -normal.y / normal.z};
}

// Integrates z along x (alongX) or y from `from` to `to` with RK4, the other coordinate fixed;
// `start` is the point at `from`. Returns z at `to`, nullopt where the slope is undefined.
std::optional<double> integrateLine(const FacetCell& c, Vec3d start, bool alongX, double to, int steps) {
  const double from = alongX ? start.x : start.y;
  const double h = (to - from) / steps;
  auto slope = [&](double u, double z) -> std::optional<double> {
    const Vec3d p = alongX ? Vec3d{u, start.y, z} : Vec3d{start.x, u, z};
    const auto g = mirrorSlope(c, p);
    if (!g) return std::nullopt;
    return alongX ? g->x : g->y;
  };
  double z = start.z;
  for (int k = 0; k < steps; ++k) {
    const double u = from + k * h;
    const auto k1 = slope(u, z);
    const auto k2 = k1 ? slope(u + h / 2, z + h / 2 * *k1) : std::nullopt;
    const auto k3 = k2 ? slope(u + h / 2, z + h / 2 * *k2) : std::nullopt;
    const auto k4 = k3 ? slope(u + h, z + h * *k3) : std::nullopt;
    if (!k4) return std::nullopt;
    z += h / 6 * (*k1 + 2 * *k2 + 2 * *k3 + *k4);
  }
  return z;
}

// Heights on the grid integrated first along the centre line of one direction, then across:
// firstAlongX = true goes along the centre row, then up and down every column.
std::optional<std::vector<double>> integrateGrid(const FacetCell& c, double zc, int n, bool firstAlongX) {
  const int mid = n / 2;
  const double dx = (c.x1 - c.x0) / (n - 1), dy = (c.y1 - c.y0) / (n - 1);
  auto coord = [&](bool x, int k) { return x ? c.x0 + k * dx : c.y0 + k * dy; };
  std::vector<double> line(size_t(n), 0.0), z(size_t(n) * size_t(n), 0.0);
  const Vec3d centre{c.centerX(), c.centerY(), zc};
  for (int k = 0; k < n; ++k) {
    const auto v =
        integrateLine(c, centre, firstAlongX, coord(firstAlongX, k), std::abs(k - mid) * kStepsPerInterval + 1);
    if (!v) return std::nullopt;
    line[size_t(k)] = *v;
  }
  for (int k = 0; k < n; ++k) {
    const Vec3d start = firstAlongX ? Vec3d{coord(true, k), c.centerY(), line[size_t(k)]}
                                    : Vec3d{c.centerX(), coord(false, k), line[size_t(k)]};
    for (int m = 0; m < n; ++m) {
      const auto v =
          integrateLine(c, start, !firstAlongX, coord(!firstAlongX, m), std::abs(m - mid) * kStepsPerInterval + 1);
      if (!v) return std::nullopt;
      const int i = firstAlongX ? k : m, j = firstAlongX ? m : k;
      z[size_t(i) + size_t(n) * size_t(j)] = *v;
    }
  }
  return z;
}

// The target height differences along the grid's edges: the mirror slope at each edge's
// midpoint (on the current heights) times the edge's length. x-edges first, then y-edges.
std::optional<std::vector<double>> edgeTargets(const FacetCell& c, int n, const std::vector<double>& z) {
  const double dx = (c.x1 - c.x0) / (n - 1), dy = (c.y1 - c.y0) / (n - 1);
  auto at = [&](int i, int j) { return z[size_t(i) + size_t(n) * size_t(j)]; };
  std::vector<double> t;
  t.reserve(2 * size_t(n) * size_t(n - 1));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const auto g = mirrorSlope(c, {c.x0 + (i + 0.5) * dx, c.y0 + j * dy, 0.5 * (at(i, j) + at(i + 1, j))});
      if (!g) return std::nullopt;
      t.push_back(g->x * dx);
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto g = mirrorSlope(c, {c.x0 + i * dx, c.y0 + (j + 0.5) * dy, 0.5 * (at(i, j) + at(i, j + 1))});
      if (!g) return std::nullopt;
      t.push_back(g->y * dy);
    }
  return t;
}

// Over-relaxed Gauss-Seidel sweeps on the normal equations of the least-squares problem "the
// heights' differences along the edges equal the targets", each edge weighted by 1/length² (so
// slope errors count alike along x and y); the centre is then put back at zc.
void solveHeights(const FacetCell& c, int n, double zc, const std::vector<double>& t, std::vector<double>& z) {
  const double dx = (c.x1 - c.x0) / (n - 1), dy = (c.y1 - c.y0) / (n - 1);
  const double wx = 1 / (dx * dx), wy = 1 / (dy * dy);
  const size_t yEdges = size_t(n) * size_t(n - 1);
  auto xt = [&](int i, int j) { return t[size_t(i) + size_t(n - 1) * size_t(j)]; };  // z(i+1,j) − z(i,j)
  auto yt = [&](int i, int j) { return t[yEdges + size_t(i) + size_t(n) * size_t(j)]; };
  auto zr = [&](int i, int j) -> double& { return z[size_t(i) + size_t(n) * size_t(j)]; };
  constexpr double kOverRelaxation = 1.7;
  for (int sweep = 0; sweep < 400; ++sweep)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        double sum = 0, weight = 0;
        if (i > 0) sum += wx * (zr(i - 1, j) + xt(i - 1, j)), weight += wx;
        if (i + 1 < n) sum += wx * (zr(i + 1, j) - xt(i, j)), weight += wx;
        if (j > 0) sum += wy * (zr(i, j - 1) + yt(i, j - 1)), weight += wy;
        if (j + 1 < n) sum += wy * (zr(i, j + 1) - yt(i, j)), weight += wy;
        zr(i, j) += kOverRelaxation * (sum / weight - zr(i, j));
      }
  const double shift = zc - zr(n / 2, n / 2);
  for (double& v : z) v += shift;
}

}  // namespace

std::vector<FacetCell> facetCells(const ReflectorSpec& spec) {
  const bool round = spec.apertureRadiusMm > 0;
  const double width = round ? 2 * spec.apertureRadiusMm : spec.apertureWidthMm;
  const double height = round ? 2 * spec.apertureRadiusMm : spec.apertureHeightMm;
  std::vector<FacetCell> cells;
  for (int row = 0; row < spec.rows; ++row)
    for (int column = 0; column < spec.columns; ++column) {
      FacetCell c;
      c.column = column;
      c.row = row;
      c.x0 = -width / 2 + width * column / spec.columns;
      c.x1 = -width / 2 + width * (column + 1) / spec.columns;
      c.y1 = height / 2 - height * row / spec.rows;
      c.y0 = height / 2 - height * (row + 1) / spec.rows;
      const size_t index = size_t(row) * size_t(spec.columns) + size_t(column);
      c.spreadDeg = facetValue(spec.spreadDeg, index);
      c.aimDeg = facetValue(spec.aimDeg, index);
      if (!round || cellMeetsDisk(c, spec.apertureRadiusMm)) cells.push_back(c);
    }
  return cells;
}

double paraboloidHeight(double focalMm, double x, double y) { return (x * x + y * y) / (4 * focalMm) - focalMm; }

Vec3d designedDirection(const FacetCell& cell, double s, double t) {
  const double h = (cell.aimDeg.h + s * cell.spreadDeg.h / 2) * kDeg;
  const double v = (cell.aimDeg.v + t * cell.spreadDeg.v / 2) * kDeg;
  return {std::cos(v) * std::sin(h), std::sin(v), std::cos(v) * std::cos(h)};
}

Error cannotReflect(const FacetCell& cell) {
  return makeError("", 0,
                   "facet (column " + std::to_string(cell.column + 1) + ", row " + std::to_string(cell.row + 1) +
                       ") cannot reflect the focus into its aim and spread: found a mirror normal across the "
                       "axis, expected one facing forward (a smaller aperture, spread or aim)");
}

Result<FacetHeights> integrateFacet(const FacetCell& cell, double focalMm, int n) {
  const double zc = paraboloidHeight(focalMm, cell.centerX(), cell.centerY());
  const auto byRows = integrateGrid(cell, zc, n, true);
  const auto byColumns = byRows ? integrateGrid(cell, zc, n, false) : std::nullopt;
  if (!byColumns) return cannotReflect(cell);
  FacetHeights out{n, std::vector<double>(byRows->size())};
  for (size_t k = 0; k < out.z.size(); ++k) out.z[k] = 0.5 * ((*byRows)[k] + (*byColumns)[k]);
  // The slopes depend on the heights (through the incoming ray): re-solve on updated slopes.
  for (int pass = 0; pass < 6; ++pass) {
    const auto targets = edgeTargets(cell, n, out.z);
    if (!targets) return cannotReflect(cell);
    solveHeights(cell, n, zc, *targets, out.z);
  }
  return out;
}

}  // namespace lampyris::cad::detail
