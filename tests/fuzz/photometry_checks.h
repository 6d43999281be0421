#pragma once
// What every photometric reader promises about a table it accepts (photometric_table.h): the
// shape checks pass, and intensities and the integral are finite and not negative.
#include <cmath>
#include <string>

#include "fuzz_input.h"
#include "lampyris/photometry/photometric_table.h"

namespace lampyris::fuzz {

inline void checkAcceptedTable(const PhotometricTable& t) {
  if (const std::string shape = checkTableShape(t); !shape.empty())
    contractBroken("accepted a table that fails its shape check: " + shape);
  for (const Vec3d& d :
       {Vec3d{0, 0, 1}, Vec3d{0, 0, -1}, Vec3d{1, 0, 0}, Vec3d{0, 0.6, 0.8}, Vec3d{-0.48, 0.6, -0.64}}) {
    const double cd = t.intensity(d);
    if (!(std::isfinite(cd) && cd >= 0))
      contractBroken("intensity " + std::to_string(cd) + " cd, expected finite and >= 0");
  }
  const double lm = t.integratedLumens();
  if (!(std::isfinite(lm) && lm >= 0))
    contractBroken("integrated " + std::to_string(lm) + " lm, expected finite and >= 0");
  (void)t.toString();
}

}  // namespace lampyris::fuzz
