#include "lampyris/core/display_colour.h"

#include <algorithm>
#include <cmath>

namespace lampyris {

LinearRgb linearSrgb(const XYZ& c, double whiteY) {
  // IEC 61966-2-1:1999, equation (5): XYZ (D65, Y of white = 1) to linear RGB.
  const double X = c.X / whiteY, Y = c.Y / whiteY, Z = c.Z / whiteY;
  return {3.2406 * X - 1.5372 * Y - 0.4986 * Z, -0.9689 * X + 1.8758 * Y + 0.0415 * Z,
          0.0557 * X - 0.2040 * Y + 1.0570 * Z};
}

double srgbEncode(double linear) {
  const double v = std::clamp(linear, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
}

namespace {
unsigned char byteOf(double unit) { return static_cast<unsigned char>(std::lround(std::clamp(unit, 0.0, 1.0) * 255)); }
}  // namespace

Rgb8 displaySrgb8(const XYZ& c, double whiteY) {
  const LinearRgb l = linearSrgb(c, whiteY);
  const double r = std::max(0.0, l.r), g = std::max(0.0, l.g), b = std::max(0.0, l.b);
  const double m = std::max({r, g, b, 1.0});
  return {byteOf(srgbEncode(r / m)), byteOf(srgbEncode(g / m)), byteOf(srgbEncode(b / m))};
}

Rgb8 falseColour(double t) {
  // matplotlib 3.6 `viridis` at t = i/16, i = 0..16 (8-bit).
  static constexpr unsigned char kStops[17][3] = {
      {68, 1, 84},    {72, 24, 106},  {71, 45, 123},  {66, 64, 134},  {59, 82, 139},  {51, 99, 141},
      {44, 114, 142}, {38, 130, 142}, {33, 145, 140}, {31, 160, 136}, {40, 174, 128}, {63, 188, 115},
      {94, 201, 98},  {132, 212, 75}, {173, 220, 48}, {216, 226, 25}, {253, 231, 37}};
  const double s = (std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0) * 16;
  const int i = std::min(15, int(s));
  const double f = s - i;
  Rgb8 out{};
  for (int k = 0; k < 3; ++k)
    out[size_t(k)] = static_cast<unsigned char>(std::lround(kStops[i][k] + f * (kStops[i + 1][k] - kStops[i][k])));
  return out;
}

}  // namespace lampyris
