#pragma once
// An 8-bit RGB raster for the PNG previews: pixels, filled rectangles, labels in a 3 × 5 pixel
// font (digits and the few signs of a number with its unit: . e + - c d / m l x), and its PNG
// encoding (8-bit RGB, no interlace, deflate by zlib). Row-major from the top-left pixel.
#include <string>
#include <vector>

#include "lampyris/core/display_colour.h"
#include "lampyris/core/error.h"

namespace lampyris {

class Raster final {
 public:
  Raster(int width, int height, Rgb8 background = {0, 0, 0});
  [[nodiscard]] int width() const { return w_; }
  [[nodiscard]] int height() const { return h_; }
  [[nodiscard]] Rgb8 at(int x, int y) const;
  void set(int x, int y, Rgb8 c);  // ignored outside the raster
  void fill(int x0, int y0, int width, int height, Rgb8 c);
  // Text with its top-left corner at (x0, y0), each font pixel `scale` × `scale` pixels; a
  // character advances 4 × scale. Characters outside the font are left blank.
  void text(int x0, int y0, const std::string& s, int scale, Rgb8 c);
  static int textWidth(const std::string& s, int scale) { return s.empty() ? 0 : int(s.size()) * 4 * scale - scale; }
  [[nodiscard]] Result<std::string> png() const;

 private:
  int w_, h_;
  std::vector<unsigned char> rgb_;
};

}  // namespace lampyris
