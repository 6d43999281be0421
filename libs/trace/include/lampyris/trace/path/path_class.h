#pragma once
// Stray-light path classes: which parts a photon went through before it reached a detector.
//
// A path class is the sequence of the photon's *visits*: a visit is a run of consecutive surface
// hits on the same part, with what happened at each hit, transmitted (T) or reflected (R). So
// entering and leaving a lens is one visit, "Lens" (its plain T T is not spelt out); a ghost
// inside a slab (in, reflected at the back, reflected at the front, out) is "Slab [T R R T]",
// apart from the direct "Slab"; a Fresnel reflection off the slab's top is "Slab [R]" and one off
// its bottom, from inside, "Slab [T R T]". A lens, then a reflector, then the lens again reads
// "Lens → Reflector → Lens", as a user says it (a single reflection on a part that is not a
// dielectric is not spelt out either). Runs of three or more alike are written "R×5"; the first
// 16 events of a visit are kept, more are shown as "…".
//
// At most `maxVisits` visits are kept; a path with more is the class of its first visits and
// "+ more". Classes are values (PathClass, ordered): tallies keyed by them merge in a fixed order
// whatever the threads and processes, and travel in a pass's tallies as numbers (packPathTally).
//
// Per pass a detector keeps, per class, the lumens it received and their first and second
// moments along the detector's two axes (u, v in mm on an illuminance receiver: where the class
// lands, the ghost's image); over passes the mean per pass, the standard error from the passes'
// spread (a class absent from a pass counted as 0 there), the share of the detector's total.
#include <array>
#include <compare>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "lampyris/scene/scene.h"

namespace lampyris {

constexpr int kMaxPathVisits = 12;   // the most `trace: path_classes: {max_visits}` may ask
constexpr int kMaxVisitEvents = 16;  // events kept per visit

struct PathClass {
  std::array<uint32_t, kMaxPathVisits> part{};
  std::array<uint16_t, kMaxPathVisits> reflected{};  // bit i: the visit's event i was a reflection
  std::array<uint8_t, kMaxPathVisits> events{};      // events of the visit, kMaxVisitEvents + 1: more
  uint8_t visits = 0;
  bool more = false;  // visits past the cap were dropped
  auto operator<=>(const PathClass&) const = default;
};

// Follows one photon's surface hits (photon_walk.h's onSurface and onBsdfSample).
class PathTracker final {
 public:
  explicit PathTracker(int maxVisits) : maxVisits_(uint8_t(maxVisits)) {}
  void reset() { current_ = PathClass{}; }
  void hit(uint32_t part);
  // The lobe sampled at the last hit (bsdf.h's flags): the visit's next event, R or T.
  void scattered(unsigned lobeFlags);
  [[nodiscard]] const PathClass& current() const { return current_; }

 private:
  PathClass current_;
  uint8_t maxVisits_;
  bool lastCounted_ = false;  // the last hit belongs to a kept visit
};

// What light did at the vertex where a camera path meets it (a visibility point, the surface a
// shadow ray leaves): left on the side it arrived from (Reflected) or through (Transmitted);
// None where no surface event joins them (light seen along a camera ray, a point in a medium).
enum class VertexEvent { None, Reflected, Transmitted };

// The class of light that reached a camera path, in the light's order: `light` is its side from
// the source to the vertex (empty for light straight from a source), `camera` the camera path's
// visits in its own order, from the eye out (a PathTracker's). With an event, both end at the
// vertex's part and the vertex joins them into one visit; the camera side is read backward,
// each visit's events too. Neighbouring visits on one part become one; past `maxVisits` the
// class keeps its first visits and "+ more".
PathClass joinPathClasses(const PathClass& light, const PathClass& camera, VertexEvent at, int maxVisits);

// One class's light on a detector in one pass: lumens, and lumens·u, ·v, ·u², ·v² (mm).
struct PathFlux {
  double lm = 0, lmU = 0, lmV = 0, lmUU = 0, lmVV = 0;
  void add(double lumens, double u, double v);
  PathFlux& operator+=(const PathFlux& o);
};
using PathTally = std::map<PathClass, PathFlux>;  // one detector, one pass (or a chunk of one)

// An image's light of one class from a deposit of luminance Y (cd/m²) in a pixel: the mean
// luminance it adds over the image's `pixels`, at the pixel's centre (u, v in pixels).
void addToImageClass(PathTally& tally, const PathClass& key, double Y, uint32_t pixel, uint32_t width, double pixels);

// Appends `tally` to `values` as numbers; readPathTally reads it back from values[at...] and
// moves `at` past it (false when the numbers are not a tally).
void packPathTally(const PathTally& tally, std::vector<double>& values);
bool readPathTally(const std::vector<double>& values, size_t& at, PathTally& tally);

// One class of a detector, over the passes.
struct PathClassResult {
  PathClass key;
  double lm = 0, sigmaLm = 0, share = 0;  // mean lumens per pass, its standard error, of the total
  double uMm = 0, vMm = 0, rmsMm = 0;     // centroid and rms radius about it (receivers)
};

// A detector's classes over its passes: sums of the per-pass figures.
class PathClassAccumulator final {
 public:
  void addPass(const PathTally& pass);
  [[nodiscard]] long passes() const { return passes_; }
  // Mean lumens per pass over all classes (the detector's total).
  [[nodiscard]] double totalLm() const;
  // Every class, the brightest first (ties in class order).
  [[nodiscard]] std::vector<PathClassResult> results() const;
  // Checkpoint: the passes and sums as numbers; restore refuses numbers that are not a state.
  [[nodiscard]] std::vector<double> state() const;
  bool restore(const std::vector<double>& state);

 private:
  struct Sums {
    PathFlux flux;    // Σ over passes
    double lmLm = 0;  // Σ lm²
  };
  std::map<PathClass, Sums> sums_;
  long passes_ = 0;
};

// Part names of a class: "Lens1 → Lens2 [T R T] → Lens1 [R] → Lens2" (`dielectric[p]`: part
// p is of a dielectric material; see the header comment).
std::string pathClassName(const PathClass& key, const std::vector<std::string>& partNames,
                          const std::vector<bool>& dielectric);
// One visit's events, "T R R T" ("R×5" for runs of three or more, "…" past the kept ones).
std::string visitEvents(const PathClass& key, size_t visit);
// The scene's part names and which parts are dielectric, for pathClassName.
std::vector<std::string> partNames(const Scene& scene);
std::vector<bool> dielectricParts(const Scene& scene);

}  // namespace lampyris
