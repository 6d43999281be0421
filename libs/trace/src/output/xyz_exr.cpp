#include "output/xyz_exr.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <filesystem>

namespace lampyris {

Status writeXyzExr(const std::string& path, int width, int height, const std::vector<double>& X,
                   const std::vector<double>& Y, const std::vector<double>& Z, const ExrAttributes& attributes,
                   const std::string& what) {
  const std::string tmp = path + ".tmp";
  try {
    Imf::Header header(width, height);
    for (const char* c : {"X", "Y", "Z"}) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
    for (const auto& [key, value] : attributes.strings) header.insert(key, Imf::StringAttribute(value));
    for (const auto& [key, value] : attributes.floats) header.insert(key, Imf::FloatAttribute(value));
    std::vector<float> x(X.begin(), X.end()), y(Y.begin(), Y.end()), z(Z.begin(), Z.end());
    Imf::FrameBuffer fb;
    const size_t xs = sizeof(float), ys = sizeof(float) * size_t(width);
    fb.insert("X", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(x.data()), xs, ys));
    fb.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(y.data()), xs, ys));
    fb.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(z.data()), xs, ys));
    Imf::OutputFile file(tmp.c_str(), header);
    file.setFrameBuffer(fb);
    file.writePixels(height);
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return Error{path, 0, 0, "cannot write the OpenEXR " + what + ": " + e.what()};
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return Error{path, 0, 0, "cannot write the file: " + ec.message()};
  }
  return {};
}

}  // namespace lampyris
