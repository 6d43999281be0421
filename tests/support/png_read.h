#pragma once
// Reads an 8-bit RGB or RGBA PNG (what the previews and Chromium's screenshots are) into RGB
// pixels, independently of the project's writer: zlib's inflate and the five PNG row filters
// (PNG specification, section 9). Interlaced or paletted files are refused (ok = false).
#include <zlib.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace lampyris::testing {

struct PngImage {
  bool ok = false;
  int width = 0, height = 0;
  std::vector<std::array<int, 3>> rgb;  // row-major from the top-left
  [[nodiscard]] std::array<int, 3> at(int x, int y) const { return rgb[size_t(y) * size_t(width) + size_t(x)]; }
};

inline uint32_t pngBe32(const std::string& s, size_t at) {
  return uint32_t((unsigned char)s[at]) << 24 | uint32_t((unsigned char)s[at + 1]) << 16 |
         uint32_t((unsigned char)s[at + 2]) << 8 | uint32_t((unsigned char)s[at + 3]);
}

inline int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

inline PngImage readPng(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string f((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  PngImage img;
  if (f.size() < 8 || f.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return img;
  std::string idat;
  int channels = 0;
  for (size_t at = 8; at + 8 <= f.size();) {
    const uint32_t n = pngBe32(f, at);
    const std::string type = f.substr(at + 4, 4);
    if (at + 12 + n > f.size()) return img;
    if (type == "IHDR") {
      img.width = int(pngBe32(f, at + 8));
      img.height = int(pngBe32(f, at + 12));
      const int depth = (unsigned char)f[at + 16], colour = (unsigned char)f[at + 17],
                interlace = (unsigned char)f[at + 20];
      if (depth != 8 || interlace != 0 || (colour != 2 && colour != 6)) return img;
      channels = colour == 2 ? 3 : 4;
    } else if (type == "IDAT") {
      idat += f.substr(at + 8, n);
    }
    at += 12 + n;
  }
  if (channels == 0) return img;
  const size_t stride = size_t(img.width) * size_t(channels);
  std::vector<unsigned char> raw(size_t(img.height) * (stride + 1));
  uLongf rawSize = uLongf(raw.size());
  if (uncompress(raw.data(), &rawSize, reinterpret_cast<const Bytef*>(idat.data()), uLong(idat.size())) != Z_OK ||
      rawSize != raw.size())
    return img;
  std::vector<unsigned char> prev(stride, 0), cur(stride);
  img.rgb.resize(size_t(img.width) * size_t(img.height));
  for (int y = 0; y < img.height; ++y) {
    const unsigned char* row = &raw[size_t(y) * (stride + 1)];
    for (size_t i = 0; i < stride; ++i) {
      const int a = i >= size_t(channels) ? cur[i - size_t(channels)] : 0, b = prev[i],
                c = i >= size_t(channels) ? prev[i - size_t(channels)] : 0;
      const int pred = row[0] == 1 ? a : row[0] == 2 ? b : row[0] == 3 ? (a + b) / 2 : row[0] == 4 ? paeth(a, b, c) : 0;
      cur[i] = static_cast<unsigned char>(row[1 + i] + pred);
    }
    for (int x = 0; x < img.width; ++x)
      for (int k = 0; k < 3; ++k)
        img.rgb[size_t(y) * size_t(img.width) + size_t(x)][size_t(k)] = cur[size_t(x * channels + k)];
    prev = cur;
  }
  img.ok = true;
  return img;
}

}  // namespace lampyris::testing
