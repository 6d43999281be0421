#include "lampyris/trace/path/embree_scene.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lampyris {

struct EmbreeScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  size_t triangles = 0;
  std::string lastError;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

void onEmbreeError(void* user, RTCError code, const char* message) {
  auto* impl = static_cast<EmbreeScene::Impl*>(user);
  impl->lastError = "Embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

// Every RTCRayHit field set in one place.
RTCRayHit makeRayHit(const Vec3f& o, const Vec3f& d, float tMax) {
  RTCRayHit rh;
  rh.ray.org_x = o.x;
  rh.ray.org_y = o.y;
  rh.ray.org_z = o.z;
  rh.ray.dir_x = d.x;
  rh.ray.dir_y = d.y;
  rh.ray.dir_z = d.z;
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = tMax;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.Ng_x = rh.hit.Ng_y = rh.hit.Ng_z = 0.0f;
  rh.hit.u = rh.hit.v = 0.0f;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

// Float vertices in double: their differences are exact and the cross product nearly so, so a
// zero here is a zero area (collinear or repeated vertices), not the rounding of a sliver.
bool isZeroArea(const Vec3f& a, const Vec3f& b, const Vec3f& c) {
  const Vec3d n = cross(Vec3d(b) - Vec3d(a), Vec3d(c) - Vec3d(a));
  return n.x == 0 && n.y == 0 && n.z == 0;
}

// Bound on the rounding error of a hit point in float, per component, in units of the float
// epsilon times the largest coordinate of the triangle: pbrt-v4 uses γ7 for the barycentric
// sum; Embree's watertight test adds a few ulps more. The error grows with the magnitude of all
// the coordinates involved, not only the one along the normal: a cap at z = 0 exactly has no
// error in z, yet a ray leaving it must still start clear of it.
constexpr double kErrorUlps = 16.0;
constexpr double kFloatEps = 0x1.0p-24;
constexpr double kMaxMargin = 1.0 / 6;

TriangleRecord makeRecord(const Vec3f& a, const Vec3f& b, const Vec3f& c, uint32_t material) {
  TriangleRecord r;
  r.v0 = a;
  r.v1 = b;
  r.v2 = c;
  r.material = material;
  const Vec3d v0(a), v1(b), v2(c);
  const Vec3d n = cross(v1 - v0, v2 - v0);
  const double len = length(n);
  r.ng = len > 0 ? n / len : Vec3d{0, 0, 1};  // zero area: never hit (see isZeroArea)
  const double magnitude = std::max({maxComponent(vabs(v0)), maxComponent(vabs(v1)), maxComponent(vabs(v2))});
  // Rounded up to the next float so the bound stays a bound.
  r.errorMm = std::nextafter(float(magnitude * (kErrorUlps * kFloatEps)), INFINITY);
  // A hit point at barycentric b_i lies b_i·h_i from the edge opposite vertex i (h_i its
  // altitude): hits with b_i < 2·error/h_i are moved to that distance, perpendicular to the
  // edge, so a ray leaving near a solid's edge or corner starts inside the solid. At most h_i/6
  // from each edge, so the margins fit in any triangle; a sliver narrower than the error itself
  // gets less.
  const Vec3d corner[3] = {v0, v1, v2};
  for (int i = 0; i < 3; ++i) {
    const double opposite = length(corner[(i + 2) % 3] - corner[(i + 1) % 3]);
    const double altitude = opposite > 0 ? len / opposite : 0;
    r.margin[i] = altitude > 0 ? float(std::min(kMaxMargin, 2 * double(r.errorMm) / altitude)) : 0.0f;
  }
  return r;
}

// Called by Embree for each candidate hit while it still traverses: start loading that
// triangle's record, so the miss overlaps the rest of the traversal instead of following it
// (without it, a dependent miss after every hit takes a quarter of the tracer's time on 10⁶
// triangles; the prefetch gains ~8 % there, and costs ~3 % of the time on a 1.6·10⁵-triangle
// lamp).
void prefetchRecord(const RTCFilterFunctionNArguments* args) {
  const auto* records = static_cast<const TriangleRecord*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    const TriangleRecord* r = records + RTCHitN_primID(args->hit, args->N, i);
    __builtin_prefetch(r);
    __builtin_prefetch(reinterpret_cast<const char*>(r) + 64);
  }
}

}  // namespace

Result<std::unique_ptr<EmbreeScene>> EmbreeScene::build(const Scene& scene) {
  std::unique_ptr<EmbreeScene> out(new EmbreeScene());
  out->impl_ = std::make_unique<Impl>();
  Impl& im = *out->impl_;
  im.device = rtcNewDevice(nullptr);
  if (!im.device)
    return Error{"", 0, 0,
                 "cannot create the Embree device (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")"};
  rtcSetDeviceErrorFunction(im.device, onEmbreeError, &im);
  im.scene = rtcNewScene(im.device);
  // Robust mode: watertight traversal, so rays do not slip between shared edges of a solid.
  rtcSetSceneFlags(im.scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(im.scene, RTC_BUILD_QUALITY_HIGH);
  out->vertices_.resize(scene.parts.size());
  out->triangles_.resize(scene.parts.size());
  for (size_t pi = 0; pi < scene.parts.size(); ++pi) {
    const Part& part = scene.parts[pi];
    RTCGeometry geom = rtcNewGeometry(im.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), part.positions.size()));
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), part.triangles.size()));
    if (!v || !idx) {
      rtcReleaseGeometry(geom);
      return Error{"", 0, 0, "Embree could not allocate buffers for part '" + part.name + "': " + im.lastError};
    }
    auto& verts = out->vertices_[pi];
    verts.reserve(part.positions.size());
    for (size_t i = 0; i < part.positions.size(); ++i) {
      const Vec3f f(part.positions[i]);
      verts.push_back(f);
      v[3 * i] = f.x;
      v[3 * i + 1] = f.y;
      v[3 * i + 2] = f.z;
    }
    auto& records = out->triangles_[pi];
    records.reserve(part.triangles.size());
    for (size_t t = 0; t < part.triangles.size(); ++t) {
      const auto& tri = part.triangles[t];
      records.push_back(makeRecord(verts[tri[0]], verts[tri[1]], verts[tri[2]], part.triangleMaterial[t]));
      if (!part.normals.empty()) {
        TriangleRecord& r = records.back();
        r.smooth = true;
        r.n0 = Vec3f(part.normals[tri[0]]);
        r.n1 = Vec3f(part.normals[tri[1]]);
        r.n2 = Vec3f(part.normals[tri[2]]);
      }
      // A triangle of zero area in float has no plane (its normal would be 0/0), yet Embree
      // can report hits on it: give it an out-of-range index, which Embree's builder skips
      // while keeping every other triangle's primID.
      const bool flat = isZeroArea(verts[tri[0]], verts[tri[1]], verts[tri[2]]);
      for (int k = 0; k < 3; ++k) idx[3 * t + size_t(k)] = flat ? RTC_INVALID_GEOMETRY_ID : tri[size_t(k)];
    }
    rtcSetGeometryUserData(geom, records.data());
    rtcSetGeometryIntersectFilterFunction(geom, prefetchRecord);
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(im.scene, geom, unsigned(pi));
    rtcReleaseGeometry(geom);
    im.triangles += part.triangles.size();
  }
  rtcCommitScene(im.scene);
  if (!im.lastError.empty()) return Error{"", 0, 0, im.lastError};
  return out;
}

EmbreeScene::~EmbreeScene() = default;

namespace {
thread_local long raysCast = 0;
}  // namespace

long EmbreeScene::raysCastOnThisThread() { return raysCast; }

RayHit EmbreeScene::intersect(const Vec3f& o, const Vec3f& d, float tMax) const {
  ++raysCast;
  RayHit h;
  if (!isFinite(o) || !isFinite(d)) return h;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh = makeRayHit(o, d, tMax);
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;
  h.hit = true;
  h.t = rh.ray.tfar;
  h.part = rh.hit.geomID;
  h.triangle = rh.hit.primID;
  h.u = rh.hit.u;
  h.v = rh.hit.v;
  return h;
}

bool EmbreeScene::occluded(const Vec3f& o, const Vec3f& d, float tMax) const {
  ++raysCast;
  if (!isFinite(o) || !isFinite(d)) return false;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh = makeRayHit(o, d, tMax);
  rtcOccluded1(impl_->scene, &ctx, &rh.ray);
  return rh.ray.tfar < 0;  // Embree sets tfar = −inf on occlusion
}

size_t EmbreeScene::triangleCount() const { return impl_->triangles; }

std::string EmbreeScene::embreeVersion() {
  return std::to_string(RTC_VERSION_MAJOR) + "." + std::to_string(RTC_VERSION_MINOR) + "." +
         std::to_string(RTC_VERSION_PATCH);
}

}  // namespace lampyris
