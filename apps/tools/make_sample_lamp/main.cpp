// make_sample_lamp [--rear-combination] OUT.step: writes a sample lamp as STEP AP214 and its LED
// positions as OUT-dir/leds.json; prints the LEDs. Without the flag, the sample rear lamp
// (rear_lamp.h, data/lamps/rear-lamp/); with it, the rear combination lamp (rear_combination.h,
// data/lamps/rear-combination/).
#include <cstdio>
#include <filesystem>
#include <string>

#include "lampyris/core/text.h"
#include "rear_combination.h"
#include "rear_lamp.h"

namespace {

std::string ledsJson(const std::vector<lampyris::samplelamp::Led>& leds) {
  std::string out = "{\"units\": \"mm\", \"leds\": [\n";
  char line[256];
  for (size_t i = 0; i < leds.size(); ++i) {
    const auto& l = leds[i];
    std::snprintf(
        line, sizeof line,
        "  {\"name\": \"%s\", \"position\": [%g, %g, %g], \"axis\": [%g, %g, %g], \"emitter_mm\": [1.0, 1.0]}%s\n",
        l.name.c_str(), l.position[0], l.position[1], l.position[2], l.axis[0], l.axis[1], l.axis[2],
        i + 1 < leds.size() ? "," : "");
    out += line;
  }
  return out + "]}\n";
}

}  // namespace

int main(int argc, char** argv) {
  const bool combination = argc == 3 && std::string(argv[1]) == "--rear-combination";
  if (argc != 2 && !combination) {
    std::fprintf(stderr, "usage: make_sample_lamp [--rear-combination] OUT.step\n");
    return 2;
  }
  const std::string out = argv[argc - 1];
  auto lamp = combination ? lampyris::samplelamp::buildRearCombination() : lampyris::samplelamp::buildRearLamp();
  if (!lamp) {
    std::fprintf(stderr, "make_sample_lamp: %s\n", lamp.error().toString().c_str());
    return 2;
  }
  if (auto s = lampyris::cad::writeStepAssembly(out, combination ? "RearCombination" : "RearLamp", lamp->parts);
      !s.ok()) {
    std::fprintf(stderr, "make_sample_lamp: %s\n", s.error().toString().c_str());
    return 2;
  }
  const std::string json = ledsJson(lamp->leds);
  const std::string ledPath = (std::filesystem::path(out).parent_path() / "leds.json").string();
  if (auto s = lampyris::writeFileAtomically(ledPath, json); !s.ok()) {
    std::fprintf(stderr, "make_sample_lamp: %s\n", s.error().toString().c_str());
    return 2;
  }
  std::printf("wrote %s and %s\n%s", out.c_str(), ledPath.c_str(), json.c_str());
  return 0;
}
