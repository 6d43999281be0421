// Each receiver's method: `auto` resolved by a pilot of binned photons (illuminance.h).
#include <cstdio>

#include "lampyris/trace/path/rng_streams.h"
#include "lampyris/trace/receivers/illuminance.h"

namespace lampyris {

namespace {

std::string who(const IlluminanceReceiver& r) { return "receiver '" + r.name + "': "; }

std::string sharesText(const std::array<double, 3>& share, long photons) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "of a pilot of %ld photons, %.0f %% of its flux arrived after a diffuse event, %.0f %% directly, "
                "%.0f %% through specular surfaces only",
                photons, 100 * share[kArrivedDiffuse], 100 * share[kArrivedDirect], 100 * share[kArrivedSpecular]);
  return buf;
}

// The auto receivers' flux by Arrival from one pass of binned photons.
std::vector<std::array<double, 3>> pilotArrivals(const Scene& scene, const EmbreeScene& embree, uint64_t seed,
                                                 long photons) {
  std::vector<IlluminanceReceiver> binned = scene.illuminance;
  for (auto& r : binned) r.method = ReceiverMethod::Photons;
  const ReceiverSet rs(binned);
  const IlluminanceTracer tracer(scene, embree, rs);
  return tracer.tracePass(seed, kPilotPass, photons).arrivedLm;
}

}  // namespace

std::vector<ReceiverChoice> chooseReceiverMethods(const Scene& scene, const EmbreeScene& embree, uint64_t seed,
                                                  long pilotPhotons) {
  std::vector<ReceiverChoice> out(scene.illuminance.size());
  bool pilot = false;
  for (size_t r = 0; r < out.size(); ++r) {
    const IlluminanceReceiver& q = scene.illuminance[r];
    ReceiverChoice& c = out[r];
    if (q.method != ReceiverMethod::Auto) {
      c.method = q.method;
      c.note = who(q) + toString(q.method) + " (its method key)";
    } else if (scene.trace.pathClasses.on) {
      c.note = who(q) + "photons (auto: path classes are kept by photon binning only)";
    } else {
      pilot = true;
    }
  }
  if (!pilot) return out;
  const auto arrived = pilotArrivals(scene, embree, seed, pilotPhotons);
  for (size_t r = 0; r < out.size(); ++r) {
    const IlluminanceReceiver& q = scene.illuminance[r];
    if (q.method != ReceiverMethod::Auto || scene.trace.pathClasses.on) continue;
    ReceiverChoice& c = out[r];
    const double total = arrived[r][0] + arrived[r][1] + arrived[r][2];
    if (!(total > 0)) {
      c.note = who(q) + "photons (auto: no photon of a pilot of " + std::to_string(pilotPhotons) + " reached it)";
      continue;
    }
    c.piloted = true;
    for (size_t a = 0; a < 3; ++a) c.share[a] = arrived[r][a] / total;
    const double found = c.share[kArrivedDirect] + c.share[kArrivedDiffuse];  // by shadow rays and gathers
    c.method = found >= kBidirectionalShare ? ReceiverMethod::Bidirectional : ReceiverMethod::Photons;
    c.note = who(q) + toString(c.method) + " (auto: " + sharesText(c.share, pilotPhotons) + ")";
  }
  return out;
}

}  // namespace lampyris
