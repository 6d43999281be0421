// Ray files (TM-25, LightTools, Zemax, Speos; recognised by content): readRayFile either
// refuses the bytes or returns rays with unit directions and finite values (ray_file.h).
#include <cmath>
#include <string>

#include "fuzz_input.h"
#include "lampyris/photometry/ray_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lampyris;
  const std::string path = fuzz::writeInput(data, size, "input.ray");
  (void)looksLikeRayFile(path);
  auto set = readRayFile(path);
  fuzz::note(set);
  if (!set) return 0;
  for (const Ray& r : set->rays) {
    const double len = length(r.direction);
    if (!(std::abs(len - 1) < 1e-6))
      fuzz::contractBroken("accepted a ray whose direction has length " + std::to_string(len));
    if (!std::isfinite(r.positionMm.x + r.positionMm.y + r.positionMm.z + r.flux + r.wavelengthNm))
      fuzz::contractBroken("accepted a ray with a non-finite value");
  }
  (void)set->toString();
  (void)describeRayFile(path, true);
  return 0;
}
