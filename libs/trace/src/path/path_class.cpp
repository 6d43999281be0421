#include "lampyris/trace/path/path_class.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "lampyris/bsdf/bsdf.h"

namespace lampyris {

void PathTracker::hit(uint32_t part) {
  PathClass& c = current_;
  if (c.more) return;
  if (c.visits > 0 && lastCounted_ && c.part[c.visits - 1] == part) return;  // the same visit goes on
  if (c.visits < maxVisits_) {
    c.part[c.visits] = part;
    c.reflected[c.visits] = 0;
    c.events[c.visits] = 0;
    ++c.visits;
    lastCounted_ = true;
    return;
  }
  c.more = true;
  lastCounted_ = false;
}

void PathTracker::scattered(unsigned lobeFlags) {
  if (!lastCounted_) return;
  const size_t v = size_t(current_.visits - 1);
  uint8_t& n = current_.events[v];
  if (n < kMaxVisitEvents && (lobeFlags & kReflection)) current_.reflected[v] |= uint16_t(1u << n);
  if (n <= kMaxVisitEvents) ++n;
}

namespace {

// A visit while classes are joined: its part and events, R bits from the first event.
struct JoinedVisit {
  uint32_t part = 0;
  uint32_t reflected = 0;
  int events = 0;  // kMaxVisitEvents + 1: more than are kept
};

// The visits of a join in order: at most both sides' and the vertex's, no allocation (a join
// runs at every deposit of a run with path classes).
struct JoinedVisits {
  std::array<JoinedVisit, 2 * kMaxPathVisits + 1> items;
  size_t size = 0;
};

// Appends `v`, as the same visit when it is on the last one's part.
void appendVisit(JoinedVisits& out, const JoinedVisit& v) {
  if (out.size == 0 || out.items[out.size - 1].part != v.part) {
    out.items[out.size++] = v;
    return;
  }
  JoinedVisit& last = out.items[out.size - 1];
  const int kept = std::min(last.events, kMaxVisitEvents);
  if (last.events <= kMaxVisitEvents) last.reflected |= (v.reflected << kept) & 0xFFFFu;
  last.events = std::min(kMaxVisitEvents + 1, last.events + v.events);
}

JoinedVisit visitOf(const PathClass& c, size_t i, bool backward) {
  JoinedVisit v{c.part[i], c.reflected[i], c.events[i]};
  if (!backward) return v;
  const int n = std::min<int>(v.events, kMaxVisitEvents);
  uint32_t bits = 0;
  for (int k = 0; k < n; ++k)
    if ((v.reflected >> k) & 1u) bits |= 1u << (n - 1 - k);
  v.reflected = bits;
  return v;
}

}  // namespace

PathClass joinPathClasses(const PathClass& light, const PathClass& camera, VertexEvent at, int maxVisits) {
  JoinedVisits visits;
  for (size_t i = 0; i < light.visits; ++i) appendVisit(visits, visitOf(light, i, false));
  // A camera side cut short has lost the visits next to the vertex: no event to place there.
  if (at != VertexEvent::None && camera.visits > 0 && !camera.more)
    appendVisit(visits, JoinedVisit{camera.part[camera.visits - 1u], at == VertexEvent::Reflected ? 1u : 0u, 1});
  for (size_t i = camera.visits; i-- > 0;) appendVisit(visits, visitOf(camera, i, true));
  PathClass out;
  out.more = light.more || camera.more || int(visits.size) > maxVisits;
  out.visits = uint8_t(std::min(visits.size, size_t(std::clamp(maxVisits, 0, kMaxPathVisits))));
  for (size_t i = 0; i < out.visits; ++i) {
    out.part[i] = visits.items[i].part;
    out.reflected[i] = uint16_t(visits.items[i].reflected);
    out.events[i] = uint8_t(visits.items[i].events);
  }
  return out;
}

void PathFlux::add(double lumens, double u, double v) {
  lm += lumens;
  lmU += lumens * u;
  lmV += lumens * v;
  lmUU += lumens * u * u;
  lmVV += lumens * v * v;
}

void addToImageClass(PathTally& tally, const PathClass& key, double Y, uint32_t pixel, uint32_t width, double pixels) {
  tally[key].add(Y / pixels, double(pixel % width) + 0.5, double(pixel / width) + 0.5);
}

PathFlux& PathFlux::operator+=(const PathFlux& o) {
  lm += o.lm;
  lmU += o.lmU;
  lmV += o.lmV;
  lmUU += o.lmUU;
  lmVV += o.lmVV;
  return *this;
}

namespace {

void packKey(const PathClass& k, std::vector<double>& v) {
  v.push_back(k.visits);
  v.push_back(k.more ? 1 : 0);
  for (int i = 0; i < k.visits; ++i) v.push_back(k.part[size_t(i)]);
  for (int i = 0; i < k.visits; ++i) v.push_back(k.reflected[size_t(i)]);
  for (int i = 0; i < k.visits; ++i) v.push_back(k.events[size_t(i)]);
}

void packFlux(const PathFlux& f, std::vector<double>& v) { v.insert(v.end(), {f.lm, f.lmU, f.lmV, f.lmUU, f.lmVV}); }

// A whole number in [0, hi] at values[at], or false.
bool readWhole(const std::vector<double>& values, size_t& at, double hi, double& out) {
  if (at >= values.size()) return false;
  out = values[at++];
  return out >= 0 && out <= hi && out == std::floor(out);
}

bool readKey(const std::vector<double>& values, size_t& at, PathClass& k) {
  double visits = 0, more = 0, x = 0;
  if (!readWhole(values, at, kMaxPathVisits, visits) || !readWhole(values, at, 1, more)) return false;
  k = PathClass{};
  k.visits = uint8_t(visits);
  k.more = more == 1;
  for (int i = 0; i < k.visits; ++i) {
    if (!readWhole(values, at, double(UINT32_MAX), x)) return false;
    k.part[size_t(i)] = uint32_t(x);
  }
  for (int i = 0; i < k.visits; ++i) {
    if (!readWhole(values, at, 65535, x)) return false;
    k.reflected[size_t(i)] = uint16_t(x);
  }
  for (int i = 0; i < k.visits; ++i) {
    if (!readWhole(values, at, kMaxVisitEvents + 1, x)) return false;
    k.events[size_t(i)] = uint8_t(x);
  }
  return true;
}

bool readNumbers(const std::vector<double>& values, size_t& at, std::initializer_list<double*> out) {
  if (at + out.size() > values.size()) return false;
  for (double* d : out) *d = values[at++];
  return true;
}

bool readFlux(const std::vector<double>& values, size_t& at, PathFlux& f) {
  return readNumbers(values, at, {&f.lm, &f.lmU, &f.lmV, &f.lmUU, &f.lmVV});
}

}  // namespace

void packPathTally(const PathTally& tally, std::vector<double>& values) {
  values.push_back(double(tally.size()));
  for (const auto& [key, flux] : tally) {
    packKey(key, values);
    packFlux(flux, values);
  }
}

bool readPathTally(const std::vector<double>& values, size_t& at, PathTally& tally) {
  double n = 0;
  if (!readWhole(values, at, double(values.size()), n)) return false;
  tally.clear();
  for (long i = 0; i < long(n); ++i) {
    PathClass k;
    PathFlux f;
    if (!readKey(values, at, k) || !readFlux(values, at, f)) return false;
    tally[k] += f;
  }
  return true;
}

void PathClassAccumulator::addPass(const PathTally& pass) {
  for (const auto& [key, flux] : pass) {
    Sums& s = sums_[key];
    s.flux += flux;
    s.lmLm += flux.lm * flux.lm;
  }
  ++passes_;
}

double PathClassAccumulator::totalLm() const {
  double sum = 0;
  for (const auto& [key, s] : sums_) sum += s.flux.lm;
  return passes_ > 0 ? sum / double(passes_) : 0;
}

std::vector<PathClassResult> PathClassAccumulator::results() const {
  std::vector<PathClassResult> out;
  const double n = double(std::max(1L, passes_)), total = totalLm();
  for (const auto& [key, s] : sums_) {
    PathClassResult r;
    r.key = key;
    r.lm = s.flux.lm / n;
    r.share = total > 0 ? r.lm / total : 0;
    r.sigmaLm = passes_ > 1 ? std::sqrt(std::max(0.0, (s.lmLm - n * r.lm * r.lm) / (n - 1)) / n)
                            : std::numeric_limits<double>::infinity();
    if (s.flux.lm > 0) {
      r.uMm = s.flux.lmU / s.flux.lm;
      r.vMm = s.flux.lmV / s.flux.lm;
      const double spread = s.flux.lmUU / s.flux.lm - r.uMm * r.uMm + s.flux.lmVV / s.flux.lm - r.vMm * r.vMm;
      r.rmsMm = std::sqrt(std::max(0.0, spread));
    }
    out.push_back(r);
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.lm > b.lm; });
  return out;
}

std::vector<double> PathClassAccumulator::state() const {
  std::vector<double> v{double(passes_), double(sums_.size())};
  for (const auto& [key, s] : sums_) {
    packKey(key, v);
    packFlux(s.flux, v);
    v.push_back(s.lmLm);
  }
  return v;
}

bool PathClassAccumulator::restore(const std::vector<double>& state) {
  size_t at = 0;
  double passes = 0, n = 0;
  if (!readWhole(state, at, 1e15, passes) || !readWhole(state, at, double(state.size()), n)) return false;
  std::map<PathClass, Sums> sums;
  for (long i = 0; i < long(n); ++i) {
    PathClass k;
    Sums s;
    if (!readKey(state, at, k) || !readFlux(state, at, s.flux) || !readNumbers(state, at, {&s.lmLm})) return false;
    sums[k] = s;
  }
  if (at != state.size()) return false;
  sums_ = std::move(sums);
  passes_ = long(passes);
  return true;
}

std::string visitEvents(const PathClass& key, size_t visit) {
  const int n = std::min<int>(key.events[visit], kMaxVisitEvents);
  std::string out;
  for (int i = 0; i < n;) {
    const bool r = (key.reflected[visit] >> i) & 1u;
    int run = 1;
    while (i + run < n && bool((key.reflected[visit] >> (i + run)) & 1u) == r) ++run;
    const char* letter = r ? "R" : "T";
    for (int k = 0; k < (run >= 3 ? 1 : run); ++k) out += std::string(out.empty() ? "" : " ") + letter;
    if (run >= 3) out += "×" + std::to_string(run);
    i += run;
  }
  if (key.events[visit] > kMaxVisitEvents) out += " …";
  return out;
}

std::string pathClassName(const PathClass& key, const std::vector<std::string>& names,
                          const std::vector<bool>& dielectric) {
  if (key.visits == 0) return "direct (no part)";
  std::string out;
  for (size_t i = 0; i < key.visits; ++i) {
    const uint32_t p = key.part[i];
    if (i > 0) out += " → ";
    out += p < names.size() ? names[p] : "part " + std::to_string(p);
    const std::string events = visitEvents(key, i);
    const bool glass = p < dielectric.size() && dielectric[p];
    if (events != (glass ? "T T" : "R") && !events.empty()) out += " [" + events + "]";
  }
  if (key.more) out += " → + more";
  return out;
}

std::vector<std::string> partNames(const Scene& scene) {
  std::vector<std::string> names;
  for (const Part& p : scene.parts) names.push_back(p.name);
  return names;
}

std::vector<bool> dielectricParts(const Scene& scene) {
  std::vector<bool> out;
  for (const Part& p : scene.parts)
    out.push_back(std::any_of(p.triangleMaterial.begin(), p.triangleMaterial.end(),
                              [&](uint32_t m) { return scene.materials[m]->isDielectric; }));
  return out;
}

}  // namespace lampyris
