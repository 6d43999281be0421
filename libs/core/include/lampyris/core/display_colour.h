#pragma once
// Colours for showing results on a screen: CIE 1931 XYZ to sRGB (IEC 61966-2-1:1999, D65
// white), and the false-colour map (matplotlib's viridis) that luminance and candela plots use.
// Linear sRGB components are relative: (1, 1, 1) is the white the caller exposes for.
#include <array>

#include "lampyris/core/cie.h"

namespace lampyris {

struct LinearRgb {
  double r = 0, g = 0, b = 0;
};
using Rgb8 = std::array<unsigned char, 3>;

// Linear sRGB of a colour, (X, Y, Z) / whiteY: D65 white of luminance whiteY gives (1, 1, 1).
// Unclamped: out of gamut shows as a negative or > 1 component.
LinearRgb linearSrgb(const XYZ& c, double whiteY);
// The sRGB transfer function (encoding), for a linear value in [0, 1] (clamped).
double srgbEncode(double linear);
// What a display shows for XYZ exposed at whiteY: negative components clipped to 0, then, when a
// component exceeds 1, all three scaled down together so the hue survives (saturated LEDs stay
// red rather than turning orange); encoded and rounded to 8 bits.
Rgb8 displaySrgb8(const XYZ& c, double whiteY);

// viridis at t in [0, 1] (clamped): 0 dark violet (68, 1, 84), 1 yellow (253, 231, 37); its
// lightness rises monotonically, so brighter always reads as brighter. Interpolated linearly
// between 17 samples of matplotlib's table; within 2 of matplotlib's 256 entries.
Rgb8 falseColour(double t);

}  // namespace lampyris
