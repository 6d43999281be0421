#pragma once
// The sample rear lamp, in millimetres: light leaves along −y (reference axis [0,-1,0]), up +z,
// right +x; about 150 × 60 × 80 mm.
//   LED_Board   y in [0, 1.6]: its front face (y = 0) carries 10 LEDs, emitting toward −y.
//   Reflector   10 paraboloid cups (sample_parts.h: focal 3 mm, focus on each LED, from just in
//               front of the board to a 12 mm aperture radius at y = −9) and a flat web joining
//               them; an open shell, metallised.
//   Lens_Outer  red PMMA plate 144 × 72 × 3 mm, exit face at y = −25, inner face at y = −22
//               carrying an 18 × 9 array of 8 mm pillow optics (spherical, R 9 mm, 1.5 mm high);
//               a closed solid, placed by its assembly placement.
//   Housing     dark grey box open toward −y, walls 2.5–3.5 mm, from y = −21.5 to y = 35.
#include "sample_parts.h"

namespace lampyris::samplelamp {

using RearLamp = SampleLamp;

Result<RearLamp> buildRearLamp();

}  // namespace lampyris::samplelamp
