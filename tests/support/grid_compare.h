#pragma once
// Two independent far-field estimates of the same lamp agree bin by bin, at family-wise
// significance α (1e-3) over every bin lit in either, with the dof of P passes (statistics.h):
// - lit in both: |a − b| within t·hypot(σa, σb);
// - lit in one (B) and dark in the other (A, Y = 0): the test of two Poisson counts. A forward
//   tally puts q = Y·rel²·ΔΩ lm into a bin per photon (variance over mean of a compound
//   Poisson sum; the median over its lit bins; 0 when it states no noise), so B holds
//   n = Y_B·ΔΩ/q_B photons there. Were both the same flux, each of them would have landed in A
//   with probability q_B/(q_A + q_B), and none did with probability (q_A/(q_A + q_B))ⁿ
//   (e^{−Y_B·ΔΩ/q_A} when B is exact, 0 when A is). The bin fails when that is below α/bins,
//   else it is dark within noise: with equal photons a bin B lights with a few stray photons
//   passes, one with 20 fails (2⁻²⁰ < 1e-3/100).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "lampyris/core/statistics.h"
#include "lampyris/photometry/intensity_grid.h"

namespace lampyris::testing {

struct GridComparison {
  int compared = 0;   // bins lit in both, compared within noise
  int darkInOne = 0;  // bins dark in one estimate, lit in the other within that one's noise
  std::vector<std::string> failures;
};

// Flux per photon in a lit bin of g (lm): the median of Y·rel²·ΔΩ.
inline double fluxPerPhoton(const IntensityGrid& g) {
  std::vector<double> q;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const size_t i = g.index(ih, iv);
      if (g.Y[i] > 0 && g.relNoise[i] > 0 && std::isfinite(g.relNoise[i]))
        q.push_back(g.Y[i] * g.relNoise[i] * g.relNoise[i] * g.binSolidAngle(ih, iv));
    }
  if (q.empty()) return 0;
  std::nth_element(q.begin(), q.begin() + long(q.size() / 2), q.end());
  return q[q.size() / 2];
}

// Probability that an estimate with flux qDark per photon saw nothing of a bin holding `flux`
// lm in an estimate with qLit per photon, if both measured the same flux.
inline double probabilityOfNone(double flux, double qDark, double qLit) {
  if (!(flux > 0)) return 1;
  if (qDark == 0) return 0;
  if (qLit == 0) return std::exp(-flux / qDark);
  return std::pow(qDark / (qDark + qLit), flux / qLit);
}

inline GridComparison compareGrids(const IntensityGrid& a, const IntensityGrid& b, long passes,
                                   const std::string& nameA, const std::string& nameB, double alpha = 1e-3) {
  GridComparison r;
  int bins = 0;
  for (size_t i = 0; i < a.Y.size(); ++i) bins += a.Y[i] > 0 || b.Y[i] > 0;
  if (bins == 0) return r;
  const double t = familyThreshold(bins, double(passes - 1), alpha);
  const double qA = fluxPerPhoton(a), qB = fluxPerPhoton(b);
  char buf[300];
  for (int iv = 0; iv < a.v.count(); ++iv)
    for (int ih = 0; ih < a.h.count(); ++ih) {
      const size_t i = a.index(ih, iv);
      const double ya = a.Y[i], yb = b.Y[i];
      if (!(ya > 0) && !(yb > 0)) continue;
      const double sa = a.relNoise[i] * ya, sb = b.relNoise[i] * yb;
      if (ya > 0 && yb > 0) {
        ++r.compared;
        if (std::abs(ya - yb) <= t * std::hypot(sa, sb)) continue;
        std::snprintf(buf, sizeof buf, "H %g V %g: %g ± %g cd %s, %g ± %g cd %s (threshold %.2f sigma)", a.h.at(ih),
                      a.v.at(iv), ya, sa, nameA.c_str(), yb, sb, nameB.c_str(), t);
        r.failures.push_back(buf);
        continue;
      }
      const bool darkA = !(ya > 0);
      const double lit = darkA ? yb : ya, litSigma = darkA ? sb : sa;
      const double pNone = probabilityOfNone(lit * a.binSolidAngle(ih, iv), darkA ? qA : qB, darkA ? qB : qA);
      if (pNone >= alpha / bins) {
        ++r.darkInOne;
        continue;
      }
      std::snprintf(buf, sizeof buf, "H %g V %g: dark in %s but %g ± %g cd in %s (probability of no photon %.2g)",
                    a.h.at(ih), a.v.at(iv), (darkA ? nameA : nameB).c_str(), lit, litSigma,
                    (darkA ? nameB : nameA).c_str(), pNone);
      r.failures.push_back(buf);
    }
  return r;
}

// compareGrids as a GoogleTest expectation; returns how many bins were compared (callers
// assert a minimum).
inline int expectGridsAgreeWithinNoise(const IntensityGrid& a, const IntensityGrid& b, long passes,
                                       const std::string& nameA, const std::string& nameB) {
  const GridComparison r = compareGrids(a, b, passes, nameA, nameB);
  for (const std::string& f : r.failures) ADD_FAILURE() << f;
  return r.compared;
}

}  // namespace lampyris::testing
