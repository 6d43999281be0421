#pragma once
// The sample rear combination lamp, in millimetres, in the rear lamp's frame: light leaves along
// −y (reference axis [0,-1,0]), up +z, right +x (outboard for a lamp on the vehicle's right);
// face 248 × 94 mm, depth 56.5 mm. Three sections side by side, each with its own LEDs, cups
// (sample_parts.h) and lens, separated by 1 mm housing walls in front of the board:
//   outboard, x 15..123:   tail and stop: 12 red LEDs (3 rows × 4, pitch 26 mm) in Reflector_Red
//                          behind Lens_Red (red PMMA, 12 × 8 mm pillows: about ±23° H, ±13° V);
//   middle,   x −47..13:   turn: 6 amber LEDs (3 × 2) in Reflector_Turn behind Lens_Clear_Turn
//                          (clear PMMA, the red lens's pillows);
//   inboard,  x −119..−49: reversing: 6 white LEDs (3 × 2) in Reflector_Reversing behind
//                          Lens_Clear_Reversing (clear PMMA, 10 × 4 mm pillows of R 6 mm: about
//                          ±35° H, ±10° V, for the reversing lamp's wide Figure A3-V).
//   LED_Board   y in [0, 1.6]: one board under all three sections; LEDs on its front face y = 0.
//   Lenses      plates 3 mm thick (exit face y = −25, inner face y = −22) with pillows 3 mm high.
//   Housing     dark grey, open toward −y, from y = −21.5 to y = 35, walls 2.5 mm.
#include "sample_parts.h"

namespace lampyris::samplelamp {

Result<SampleLamp> buildRearCombination();

}  // namespace lampyris::samplelamp
