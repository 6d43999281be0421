#include "lampyris/trace/image_output.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "lampyris/core/text.h"

namespace lampyris {

namespace {

Status renameInto(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return Error{path, 0, 0, "cannot write the file: " + ec.message()};
  }
  return {};
}

// --- a minimal PNG writer: stored (uncompressed) deflate blocks, CRC-32 and Adler-32 -------
uint32_t crc32(const unsigned char* p, size_t n, uint32_t c = 0xFFFFFFFFu) {
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c;
}

void put32(std::string& s, uint32_t v) {
  for (int i = 3; i >= 0; --i) s.push_back(char((v >> (8 * i)) & 0xFF));
}

void chunk(std::string& out, const char* type, const std::string& data) {
  put32(out, uint32_t(data.size()));
  std::string body = std::string(type, 4) + data;
  out += body;
  put32(out, crc32(reinterpret_cast<const unsigned char*>(body.data()), body.size()) ^ 0xFFFFFFFFu);
}

std::string encodePng(int w, int h, const std::vector<unsigned char>& rgb) {
  std::string raw;
  for (int y = 0; y < h; ++y) {
    raw.push_back(0);  // filter: none
    raw.append(reinterpret_cast<const char*>(&rgb[size_t(y) * size_t(w) * 3]), size_t(w) * 3);
  }
  std::string z = "\x78\x01";
  uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  for (size_t pos = 0; pos < raw.size() || pos == 0;) {
    const size_t n = std::min<size_t>(65535, raw.size() - pos);
    const bool final = pos + n >= raw.size();
    z.push_back(final ? 1 : 0);
    z.push_back(char(n & 0xFF));
    z.push_back(char(n >> 8));
    z.push_back(char(~n & 0xFF));
    z.push_back(char((~n >> 8) & 0xFF));
    z.append(raw, pos, n);
    pos += n;
    if (final) break;
  }
  put32(z, (b << 16) | a);
  std::string out = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  put32(ihdr, uint32_t(w));
  put32(ihdr, uint32_t(h));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);
  chunk(out, "IHDR", ihdr);
  chunk(out, "IDAT", z);
  chunk(out, "IEND", "");
  return out;
}

// 3x5 digits and the few signs the scale labels need.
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
    default:
      return "000000000000000";
  }
}

void drawText(std::vector<unsigned char>& rgb, int w, int h, int x0, int y0, const std::string& text, int scale) {
  for (size_t i = 0; i < text.size(); ++i) {
    const char* g = glyph(text[i]);
    for (int gy = 0; gy < 5; ++gy)
      for (int gx = 0; gx < 3; ++gx) {
        if (g[gy * 3 + gx] != '1') continue;
        for (int sy = 0; sy < scale; ++sy)
          for (int sx = 0; sx < scale; ++sx) {
            const int x = x0 + int(i) * 4 * scale + gx * scale + sx, y = y0 + gy * scale + sy;
            if (x < 0 || y < 0 || x >= w || y >= h) continue;
            for (int c = 0; c < 3; ++c) rgb[(size_t(y) * size_t(w) + size_t(x)) * 3 + size_t(c)] = 255;
          }
      }
  }
}

unsigned char srgbByte(double linear) {
  const double v = std::clamp(linear, 0.0, 1.0);
  const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
  return static_cast<unsigned char>(std::lround(s * 255));
}

std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

Status writeImageExr(const ImageResult& img, const std::string& path) {
  const std::string tmp = path + ".tmp";
  try {
    Imf::Header header(img.width, img.height);
    header.channels().insert("X", Imf::Channel(Imf::FLOAT));
    header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    header.insert("pixelMm", Imf::FloatAttribute(float(img.pixelMm)));
    header.insert("units", Imf::StringAttribute("cd/m2"));
    header.insert("method", Imf::StringAttribute(toString(img.plan.method)));
    const size_t n = size_t(img.width) * size_t(img.height);
    std::vector<float> X(n), Y(n), Z(n);
    for (size_t i = 0; i < n; ++i) {
      X[i] = float(img.X[i]);
      Y[i] = float(img.Y[i]);
      Z[i] = float(img.Z[i]);
    }
    Imf::FrameBuffer fb;
    const size_t xs = sizeof(float), ys = sizeof(float) * size_t(img.width);
    fb.insert("X", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(X.data()), xs, ys));
    fb.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(Y.data()), xs, ys));
    fb.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(Z.data()), xs, ys));
    {
      Imf::OutputFile file(tmp.c_str(), header);
      file.setFrameBuffer(fb);
      file.writePixels(img.height);
    }
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return Error{path, 0, 0, std::string("cannot write the OpenEXR image: ") + e.what()};
  }
  return renameInto(tmp, path);
}

Status writeImagePng(const ImageResult& img, const std::string& path) {
  const int w = std::max(img.width, 120), barH = 12, textH = 14, h = img.height + barH + textH;
  std::vector<unsigned char> rgb(size_t(w) * size_t(h) * 3, 0);
  std::vector<double> sorted(img.Y);
  std::sort(sorted.begin(), sorted.end());
  double white = sorted.empty() ? 1 : sorted[std::min(sorted.size() - 1, size_t(0.995 * double(sorted.size())))];
  if (!(white > 0)) white = sorted.empty() || !(sorted.back() > 0) ? 1 : sorted.back();
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const size_t i = size_t(y) * size_t(img.width) + size_t(x);
      const double X = img.X[i] / white, Y = img.Y[i] / white, Z = img.Z[i] / white;
      const double r = 3.2406 * X - 1.5372 * Y - 0.4986 * Z, g = -0.9689 * X + 1.8758 * Y + 0.0415 * Z,
                   b = 0.0557 * X - 0.2040 * Y + 1.0570 * Z;
      // Keep the hue of out-of-gamut colours (saturated LEDs): scale down rather than clip.
      const double m = std::max({r, g, b, 1.0});
      unsigned char* p = &rgb[(size_t(y) * size_t(w) + size_t(x)) * 3];
      p[0] = srgbByte(std::max(0.0, r) / m);
      p[1] = srgbByte(std::max(0.0, g) / m);
      p[2] = srgbByte(std::max(0.0, b) / m);
    }
  // The scale: grey from 0 to the white level (linear luminance), labelled in cd/m².
  for (int y = img.height + 2; y < img.height + barH - 2; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        rgb[(size_t(y) * size_t(w) + size_t(x)) * 3 + size_t(c)] = srgbByte(double(x) / (w - 1));
  drawText(rgb, w, h, 1, img.height + barH + 2, "0", 2);
  const std::string top = shortNumber(white) + "cd/m2";
  drawText(rgb, w, h, w - int(top.size()) * 8 - 1, img.height + barH + 2, top, 2);
  LAMPYRIS_TRY(writeFileAtomically(path, encodePng(w, h, rgb)));
  return {};
}

Status writeImageFiles(const ImageResult& image, const std::string& dir) {
  const std::string base = (std::filesystem::path(dir) / ("image_" + image.name)).string();
  LAMPYRIS_TRY(writeImageExr(image, base + ".exr"));
  LAMPYRIS_TRY(writeImagePng(image, base + ".png"));
  return {};
}

void writeImageJson(JsonWriter& j, const ImageResult& r) {
  j.beginObject();
  j.field("name", r.name).field("method", toString(r.plan.method)).field("photon_pass", r.plan.photonPass);
  j.field("width", r.width).field("height", r.height).field("pixel_mm", r.pixelMm);
  j.field("passes", r.passes).field("photons", r.photons).field("visibility_points", r.visibilityPoints);
  j.field("resumed_from_pass", r.resumedFromPass).field("samples_per_pixel", r.plan.samplesPerPixel);
  j.key("integration_radius").beginObject();
  j.field("unit", "pixel footprint").field("mean_over_passes", r.radiusScaleMean).field("last_pass", r.radiusScaleLast);
  j.endObject();
  j.key("passes_per_rank").beginArray();
  for (long n : r.passesPerRank) j.value(n);
  j.endArray();
  j.field("noise", r.noise).field("seconds", r.seconds).field("stop_reason", toString(r.reason));
  j.field("mean_cd_m2", r.stats.meanCdM2).field("max_cd_m2", r.stats.maxCdM2);
  j.field("uniformity_min_max", r.stats.uniformityMinMax).field("uniformity_min_mean", r.stats.uniformityMinMean);
  j.field("lit_pixels", r.stats.litPixels).field("lit_threshold_cd_m2", r.stats.litThresholdCdM2);
  if (r.pixelMm > 0) j.field("intensity_cd", r.intensity.cd).field("intensity_sigma_cd", r.intensity.sigma);
  j.key("plan").beginArray();
  for (const auto& n : r.plan.notes) j.value(n);
  j.endArray();
  j.endObject();
}

}  // namespace lampyris
