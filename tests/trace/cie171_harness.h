#pragma once
// Runs the CIE 171:2006 cases through the real loader and photon tracer and compares each
// receiver cell with its answer (tests only). The spectrum is one cell of the wavelength sampler
// (0.25 nm at 555 nm): every photon carries the same luminous weight w = Φ/N, and one that
// reaches a receiver after one diffuse reflection of factor ρ carries ρw, so a cell's flux over
// that weight is a binomial count and its standard error follows from the expected share alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "lampyris/core/statistics.h"
#include "lampyris/trace/lights/light.h"
#include "lampyris/trace/receivers/illuminance.h"
#include "trace_harness.h"

namespace lampyris::cie171 {

// Loads `yaml` with `line.csv` (the one-cell spectrum) and `isotropic.ies` (type C, the same
// intensity from γ = 0° to 180°: an isotropic point source, scaled by the scene's flux_lm) beside it.
inline testing::LoadedScene load(const std::string& name, const std::string& yaml) {
  const auto dir = testing::testDir(name);
  testing::writeText(dir / "line.csv", "nm,value\n555,1\n555.25,1\n");
  testing::writeText(dir / "isotropic.ies",
                     "IESNA:LM-63-2002\n[TEST] isotropic point source\nTILT=NONE\n1 -1 1 3 1 1 2 0 0 0\n1 1 0\n"
                     "0 90 180\n0\n1000 1000 1000\n");
  return testing::loadInline(dir, yaml);
}

// One receiver as a YAML list item (mm).
inline std::string receiver(const std::string& name, const Vec3d& c, const Vec3d& normal, const Vec3d& up,
                            double widthMm, double heightMm, int cellsU, int cellsV) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "    - {name: %s, rectangle: {center: [%.9g, %.9g, %.9g], normal: [%g, %g, %g], up: [%g, %g, %g],"
                " size: [%.9g, %.9g]}, pixels: [%d, %d]}\n",
                name.c_str(), c.x, c.y, c.z, normal.x, normal.y, normal.z, up.x, up.y, up.z, widthMm, heightMm, cellsU,
                cellsV);
  return buf;
}

// The centre of cell `cell` of receiver r in the scene (mm).
inline Vec3d cellCentre(const ReceiverSet& rs, size_t r, size_t cell) {
  const IlluminanceReceiver& q = rs.receiver(r);
  const Vec2d uv = rs.cellCentreMm(r, cell);
  return q.center + q.frame.x * uv.x + q.frame.y * uv.y;
}

// The flat index of the cell of receiver r whose centre is `p` (mm).
inline size_t cellAt(const ReceiverSet& rs, size_t r, const Vec3d& p) {
  for (size_t c = 0; c < rs.firstCell(r + 1) - rs.firstCell(r); ++c)
    if (length(cellCentre(rs, r, c) - p) < 1e-3) return rs.firstCell(r) + c;
  ADD_FAILURE() << "no cell centred at " << p.x << ", " << p.y << ", " << p.z << " mm";
  return 0;
}

// The half-axes (m) of the cells of receiver r: along its right and its up.
inline std::pair<Vec3d, Vec3d> cellHalfAxesM(const ReceiverSet& rs, size_t r) {
  const IlluminanceReceiver& q = rs.receiver(r);
  return {q.frame.x * (q.widthMm / q.cellsU / 2e3), q.frame.y * (q.heightMm / q.cellsV / 2e3)};
}

// One measurement point of a case: its label, the published answer at the point, the case's
// formula at the point and averaged over the receiver cell centred on it (the last two in the
// published unit), and the cell's expected share of the traced flux.
struct CasePoint {
  std::string label;
  double published = 0, formulaPoint = 0, formulaCell = 0;
  size_t cell = 0;  // flat ReceiverSet index
  double share = 0;
};

// Every cell's count (its flux over photonLumens) against N·share at the normal family
// threshold over the points (false alarm 1e-3 in all), and the cells' total against N·Σshare
// within 3.29 of its binomial σ (1e-3: a bias common to all cells, too small for one cell to
// show, shows there); prints, per point, Lampyris's cell figure with its standard error in the
// published unit (unit = the unit per lumen of cell flux), the same scaled to the point
// (× formulaPoint/formulaCell) and its deviation from the published answer.
inline void expectCounts(const std::vector<CasePoint>& points, const IlluminancePass& pass, double photonLumens,
                         long photons, double unitPerLm, const char* unit) {
  const double z = familyThreshold(double(points.size()), INFINITY);
  std::printf("%-4s %10s %10s %10s %12s %10s %10s %7s\n", "pt", "published", "formula", "cell", "Lampyris", "sigma",
              "at point", "dev %");
  double totalCount = 0, totalShare = 0;
  for (const CasePoint& p : points) {
    const double expected = double(photons) * p.share, count = pass.cellLumens[p.cell].Y / photonLumens;
    totalCount += count;
    totalShare += p.share;
    const double sigma = std::sqrt(expected * (1 - p.share));
    EXPECT_NEAR(count, std::round(count), 0.05) << p.label << ": photons of unequal weight (not a count)";
    if (expected == 0) {
      EXPECT_EQ(count, 0) << p.label << ": light where the case has none";
    } else {
      EXPECT_LE(std::abs(count - expected), z * sigma)
          << p.label << ": " << count << " photons, expected " << expected << " ± " << sigma;
    }
    const double got = count * photonLumens * unitPerLm, err = sigma * photonLumens * unitPerLm;
    const double atPoint = p.formulaCell > 0 ? got * p.formulaPoint / p.formulaCell : got;
    std::printf("%-4s %10.6g %10.6g %10.6g %12.6g %10.3g %10.6g %+7.2f\n", p.label.c_str(), p.published, p.formulaPoint,
                p.formulaCell, got, err, atPoint, p.published > 0 ? 100 * (atPoint / p.published - 1) : 0.0);
  }
  const double totalExpected = double(photons) * totalShare;
  const double totalSigma = std::sqrt(totalExpected * std::max(0.0, 1 - totalShare));
  const double totalZ = totalSigma > 0 ? (totalCount - totalExpected) / totalSigma : 0;
  if (totalShare < 1 - 1e-9) {  // cells that take all the light: their sum is the caller's check
    EXPECT_LE(std::abs(totalZ), 3.29) << "all cells together: " << totalCount << " photons, expected " << totalExpected;
  }
  std::printf("%s; threshold %.2f sigma over %zu points; all cells together %+.2f %% (z %+.2f)\n", unit, z,
              points.size(), 100 * (totalCount / totalExpected - 1), totalZ);
}

// The case's formula reproduces the published table: within `relTol` of each nonzero value
// (the table's own rounding), and below `absTol` where it prints 0.
inline void expectFormulaMatchesTable(const std::vector<CasePoint>& points, double relTol, double absTol = 0) {
  for (const CasePoint& p : points) {
    if (p.published == 0)
      EXPECT_LE(p.formulaPoint, absTol) << p.label;
    else
      EXPECT_NEAR(p.formulaPoint, p.published, relTol * p.published) << p.label;
  }
}

}  // namespace lampyris::cie171
