// Ansys Speos binary ray files (.ray), little-endian float32: a 28-byte header of the
// radiant flux [W], five words whose meaning is not documented in the sources used here
// (always 2.0 in the files seen), and the luminous flux [lm]; then rays of
// x y z l m n λ[nm] E. There is no magic number and no ray count: the file is recognised by
// its size (28 + 32·n bytes). E is the ray's relative radiometric energy; Speos scales the
// rays so that they carry the stated radiant flux. Layout as read by ansys/optical-automation
// (post_process/dpf_rayfile.py); positions in mm.
#include <cmath>

#include "ray_reader.h"

namespace lampyris::rayfile {

Result<RaySet> readSpeosBinary(const BinaryView& f) {
  constexpr size_t kHeader = 28, kStride = 32;
  if (!f.has(0, kHeader)) return f.truncated(0, kHeader, "the Speos ray file header");
  if ((f.size() - kHeader) % kStride)
    return f.error(kHeader + (f.size() - kHeader) / kStride * kStride,
                   "found " + std::to_string((f.size() - kHeader) % kStride) +
                       " bytes after the last whole ray, expected whole 32-byte rays");
  const double watts = double(f.at<float>(0)), lumens = double(f.at<float>(24));
  if (!std::isfinite(watts) || watts < 0)
    return f.error(0, "found radiant flux " + num(watts) + ", expected a flux >= 0");
  if (!std::isfinite(lumens) || lumens < 0)
    return f.error(24, "found luminous flux " + num(lumens) + ", expected a flux >= 0");
  const size_t count = (f.size() - kHeader) / kStride;
  if (count == 0) return f.error(kHeader, "found no rays after the header, expected at least one 32-byte ray");

  RaySet set;
  set.format = "Speos binary";
  set.fluxIsRadiometric = true;
  set.hasWavelengths = true;
  set.totalFlux = watts;
  set.statedWatts = watts;
  set.statedLumens = lumens;
  std::string words;
  for (size_t k = 1; k <= 5; ++k) words += (k > 1 ? " " : "") + num(double(f.at<float>(4 * k)));
  set.header = {{"radiant flux [W]", num(watts)},
                {"header words 2-6 (undocumented)", words},
                {"luminous flux [lm]", num(lumens)}};
  const RayRecords records{kHeader, kStride, count, true,
                           " (the file was recognised as a Speos .ray by its size alone)"};
  LAMPYRIS_TRY(readRayRecords(
      f, records,
      [](const RayRecord& rec, Ray& r) {
        r.positionMm = {rec.item(0), rec.item(1), rec.item(2)};
        r.direction = {rec.item(3), rec.item(4), rec.item(5)};
        r.wavelengthNm = rec.item(6);
        r.flux = rec.item(7);
      },
      set));
  return set;
}

}  // namespace lampyris::rayfile
