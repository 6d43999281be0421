#pragma once
// Opens a page in Debian's headless Chromium and returns its DOM and console log.
#include <filesystem>
#include <string>

#include "cli.h"

namespace lampyris::testing {

constexpr const char* kChromium = "/usr/bin/chromium";

struct RenderedPage {
  int status = -1;
  std::string dom, log;  // log: stderr with --enable-logging, where console messages appear
};

inline RenderedPage renderInChromium(const std::filesystem::path& html, const std::filesystem::path& scratch) {
  const auto profile = scratch / "chromium-profile";
  std::filesystem::create_directories(profile);
  const auto out = scratch / "dom.html", err = scratch / "chromium.log";
  const std::string cmd =
      std::string("timeout 120 ") + kChromium +
      " --headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update"
      " --disable-sync --no-first-run --user-data-dir='" +
      profile.string() + "' --enable-logging=stderr --v=0 --dump-dom 'file://" +
      std::filesystem::absolute(html).string() + "' > '" + out.string() + "' 2> '" + err.string() + "'";
  RenderedPage p;
  p.status = std::system(cmd.c_str());
  p.dom = slurp(out);
  p.log = slurp(err);
  return p;
}

}  // namespace lampyris::testing
