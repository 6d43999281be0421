#include "lampyris/trace/output/raster.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>

namespace lampyris {

namespace {

void put32(std::string& s, uint32_t v) {
  for (int i = 3; i >= 0; --i) s.push_back(char((v >> (8 * i)) & 0xFF));
}

// One PNG chunk: length, type, data, CRC-32 of type and data.
void chunk(std::string& out, const char* type, const std::string& data) {
  put32(out, uint32_t(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  put32(out, uint32_t(crc32(0L, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
}

// 3 × 5 glyphs, rows top to bottom.
const char* glyph(char c) {
  switch (c) {
    case '0':
      return "111101101101111";
    case '1':
      return "010110010010111";
    case '2':
      return "111001111100111";
    case '3':
      return "111001111001111";
    case '4':
      return "101101111001001";
    case '5':
      return "111100111001111";
    case '6':
      return "111100111101111";
    case '7':
      return "111001001001001";
    case '8':
      return "111101111101111";
    case '9':
      return "111101111001111";
    case '.':
      return "000000000000010";
    case 'e':
      return "000111111100111";
    case '+':
      return "000010111010000";
    case '-':
      return "000000111000000";
    case 'c':
      return "000111100100111";
    case 'd':
      return "001001111101111";
    case '/':
      return "001001010100100";
    case 'm':
      return "000111111101101";
    case 'l':
      return "010010010010011";
    case 'x':
      return "000101010010101";
    default:
      return "000000000000000";
  }
}

}  // namespace

Raster::Raster(int width, int height, Rgb8 background)
    : w_(std::max(width, 1)), h_(std::max(height, 1)), rgb_(size_t(w_) * size_t(h_) * 3) {
  fill(0, 0, w_, h_, background);
}

Rgb8 Raster::at(int x, int y) const {
  const size_t i = (size_t(y) * size_t(w_) + size_t(x)) * 3;
  return {rgb_[i], rgb_[i + 1], rgb_[i + 2]};
}

void Raster::set(int x, int y, Rgb8 c) {
  if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
  std::copy(c.begin(), c.end(), rgb_.begin() + std::ptrdiff_t((size_t(y) * size_t(w_) + size_t(x)) * 3));
}

void Raster::fill(int x0, int y0, int width, int height, Rgb8 c) {
  for (int y = std::max(y0, 0); y < std::min(y0 + height, h_); ++y)
    for (int x = std::max(x0, 0); x < std::min(x0 + width, w_); ++x) set(x, y, c);
}

void Raster::text(int x0, int y0, const std::string& s, int scale, Rgb8 c) {
  for (size_t i = 0; i < s.size(); ++i) {
    const char* g = glyph(s[i]);
    for (int gy = 0; gy < 5; ++gy)
      for (int gx = 0; gx < 3; ++gx)
        if (g[gy * 3 + gx] == '1') fill(x0 + int(i) * 4 * scale + gx * scale, y0 + gy * scale, scale, scale, c);
  }
}

Result<std::string> Raster::png() const {
  std::string raw;
  raw.reserve(size_t(h_) * (size_t(w_) * 3 + 1));
  for (int y = 0; y < h_; ++y) {
    raw.push_back(0);  // filter: none
    raw.append(reinterpret_cast<const char*>(&rgb_[size_t(y) * size_t(w_) * 3]), size_t(w_) * 3);
  }
  uLongf zSize = compressBound(uLong(raw.size()));
  std::string z(zSize, '\0');
  if (compress2(reinterpret_cast<Bytef*>(z.data()), &zSize, reinterpret_cast<const Bytef*>(raw.data()),
                uLong(raw.size()), 6) != Z_OK)  // the buffer has compressBound bytes: only memory can run out
    return Error{"", 0, 0,
                 "cannot compress a " + std::to_string(w_) + " × " + std::to_string(h_) + " PNG: out of memory"};
  z.resize(zSize);
  std::string out = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  put32(ihdr, uint32_t(w_));
  put32(ihdr, uint32_t(h_));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, no filter choice, no interlace
  chunk(out, "IHDR", ihdr);
  chunk(out, "IDAT", z);
  chunk(out, "IEND", "");
  return out;
}

}  // namespace lampyris
