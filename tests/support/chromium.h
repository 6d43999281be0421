#pragma once
// Opens a page in Debian's headless Chromium: its DOM and console log, or a screenshot.
#include <filesystem>
#include <string>

#include "cli.h"

namespace lampyris::testing {

constexpr const char* kChromium = "/usr/bin/chromium";

struct RenderedPage {
  int status = -1;
  std::string dom, log;  // log: stderr with --enable-logging, where console messages appear
};

// Chromium with a throw-away profile in `scratch`, nothing fetched, time-limited.
inline std::string chromiumCommand(const std::filesystem::path& scratch) {
  const auto profile = scratch / "chromium-profile";
  std::filesystem::create_directories(profile);
  return std::string("timeout 120 ") + kChromium +
         " --headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update"
         " --disable-sync --no-first-run --user-data-dir='" +
         profile.string() + "'";
}

inline std::string fileUrl(const std::filesystem::path& html) {
  return "'file://" + std::filesystem::absolute(html).string() + "'";
}

inline RenderedPage renderInChromium(const std::filesystem::path& html, const std::filesystem::path& scratch) {
  const auto out = scratch / "dom.html", err = scratch / "chromium.log";
  const std::string cmd = chromiumCommand(scratch) + " --enable-logging=stderr --v=0 --dump-dom " + fileUrl(html) +
                          " > '" + out.string() + "' 2> '" + err.string() + "'";
  RenderedPage p;
  p.status = std::system(cmd.c_str());
  p.dom = slurp(out);
  p.log = slurp(err);
  return p;
}

// The page as a `width` × `height` CSS-pixel window shows it, one screen pixel per CSS pixel,
// into `png`; returns the exit status (0 when written).
inline int screenshotInChromium(const std::filesystem::path& html, const std::filesystem::path& scratch, int width,
                                int height, const std::filesystem::path& png) {
  const std::string cmd = chromiumCommand(scratch) +
                          " --hide-scrollbars --force-device-scale-factor=1 --window-size=" + std::to_string(width) +
                          "," + std::to_string(height) + " --screenshot='" + png.string() + "' " + fileUrl(html) +
                          " > '" + (scratch / "screenshot.log").string() + "' 2>&1";
  return std::system(cmd.c_str());
}

}  // namespace lampyris::testing
