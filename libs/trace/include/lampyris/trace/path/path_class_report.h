#pragma once
// A detector's stray-light path classes as run.json shows them: the `top` brightest classes
// named by their parts (path_class.h), each with its lumens, standard error, relative noise and
// share of the detector's total, on an illuminance receiver also where it lands (centroid and
// rms radius on the receiver, mm); the rest summed as "other". On an image a class's figure is
// the mean luminance it adds over the image (cd/m²; on an orthographic image also as intensity,
// cd), and where it lands is its centroid and rms radius in pixels (the ghost's place).
#include <optional>
#include <string>
#include <vector>

#include "lampyris/core/json_writer.h"
#include "lampyris/trace/path/path_class.h"

namespace lampyris {

struct PathClassReport {
  int maxVisits = 0;
  size_t classes = 0;  // distinct classes seen
  long passes = 0;
  double totalLm = 0;  // mean per pass, the detector's total
  struct Row {
    std::string name;                 // "Lens → Reflector → Lens"
    std::vector<std::string> parts;   // one per visit
    std::vector<std::string> events;  // one per visit: "T R R T"
    PathClassResult result;
  };
  std::vector<Row> top;  // the brightest first
  double otherLm = 0, otherShare = 0;
  bool onReceiver = false;  // centroids are receiver (u, v), mm
  // What the lumens stand for: a detector's flux (lm), or an image's mean luminance (cd/m²,
  // centroids in pixels, u = column, v = row from the top-left corner).
  enum class Measure { Flux, ImageLuminance } measure = Measure::Flux;
  double cdPerImageLuminance = 0;  // an orthographic image's intensity per cd/m² of its mean; else 0
};

PathClassReport pathClassReport(const PathClassAccumulator& acc, const Scene& scene, bool onReceiver);

// "path_classes": {...} as a field of the detector's object.
void writePathClassesJson(JsonWriter& json, const PathClassReport& report);

}  // namespace lampyris
