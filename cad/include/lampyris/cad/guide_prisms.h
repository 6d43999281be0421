#pragma once
// The prisms of a generated light guide (lampyris/cad/generate.h, LightGuideSpec): where they sit
// along the guide, how deep each is, and the flux model that designs the depths for an even
// luminance (`uniform`). docs/design.md, section "Light guide", derives the model.
//
// Flux model (docs/design.md, "Light guide", derives and calibrates it). A V groove of depth d
// takes the light crossing the zone above its apex, the circular segment of height d of the
// cross-section, and sends it out through the opposite wall. Ahead of the first prism the zone
// holds c(d) = segment area / (π r²) of the flux; a prism empties it, so a later one finds new
// content only where it is deeper than every prism before it, of which it sends out ζ; and the
// light that crosses into the emptied zone through its chord, 2 √(2 r d − d²), at β per mm of
// guide per mm of chord (in units of Φ / (π r²)) over the refill length L before it:
//     x(d, d_before) = ζ max(0, c(d) − c(d_before)) + min(1, d / (L tan γ)) β L chord(d) / (π r²)
// Between prisms the guided light is absorbed: over one pitch p it keeps k = exp(−α · g · p),
// α the material's absorption per mm and g = 2 / (1 + cos θc) the mean path per mm of guide of
// light filling the TIR cone (sin θc = 1/n). For an even luminance every prism extracts the same
// flux E: with Φ_i the flux reaching prism i, prism i extracts f_i = E / Φ_i and
// Φ_{i+1} = (Φ_i − E) · k. The depths follow from the first prism on, d_i solving
// x(d_i, max d_<i) = f_i, with E chosen (bisection) so the last prism is d_max deep: it cannot
// take all that reaches it (the rest leaves through the end face). Without absorption and with
// the end's loss ρ = (1 − f_last) / f_last (in units of E), f_i = 1 / (N − i + ρ): the rule "prism
// i of N extracts 1/(N − i) of what reaches it", with the light leaving the end counted.
#include <cstddef>
#include <vector>

#include "lampyris/cad/generate.h"
#include "lampyris/core/error.h"

namespace lampyris::cad {

// The depth of the deepest (last) prism of a uniform design when the spec gives none: 0.4 of the
// rod's radius, or less so that a groove (2d / tan angle wide at the surface) takes at most 0.9 of
// the pitch: grooves that overlap shade each other and the capture share c(d) no longer holds.
inline constexpr double kDefaultUniformMaxDepthOverRadius = 0.4;
inline constexpr double kDefaultUniformMaxGrooveWidthOverPitch = 0.9;
double defaultUniformMaxDepthMm(const LightGuideSpec& spec);

// The guide's length along its curve (the segment, or the B-spline through the points).
Result<double> lightGuideLengthMm(const LightGuideSpec& spec);

// Length kept free of prisms at each end: half a pitch, 2 mm, and the widest half-groove a depth
// below the radius can have at the rod's surface (r / tan angle), so no groove reaches an end face.
double prismEndClearanceMm(const LightGuideSpec& spec);

// Arc lengths (mm from the input face) of the prisms: every pitch, centred between the clearances.
// Empty when the spec has no prisms or the guide is too short for one.
std::vector<double> prismStationsMm(const LightGuideSpec& spec, double guideLengthMm);

// c(d): the share of the cross-section a prism of depth `depthMm` opens (segment / disk area).
double prismCaptureShare(double depthMm, double radiusMm);
// The inverse of c on [0, r]: the depth whose capture share is `share` (clamped to [0, 1/2]).
double depthForCaptureShare(double share, double radiusMm);
// g: mean path length per mm of guide of light filling the TIR cone, 2 / (1 + cos θc).
double guidedPathFactor(double ior);
// k: the part of the guided flux that survives absorption over one pitch.
double attenuationPerPitch(const LightGuideSpec& spec);

// β: the refill rate of an emptied zone, calibrated on a traced Ø 6 mm PMMA guide fed by a
// Lambertian die (docs/design.md): the light that stays guided after the first prisms runs at
// shallow angles, so far less of it crosses a chord than of light filling the TIR cone (0.17).
inline constexpr double kZoneRefill = 0.008;
// ζ: the part of a newly opened zone's light a prism sends out (the rest, steep rays meeting its
// face below the critical angle, crosses the groove and runs on), calibrated likewise.
inline constexpr double kZoneCapture = 0.5;
// The chord of the zone a prism of depth d opens across the rod's cross-section, 2 √(2 r d − d²).
double prismChordMm(double depthMm, double radiusMm);
// The refill is faster near the input, where steep rays (which cross a chord often) are still
// guided: over the pitch before a prism `arcMm` from the input face the zone refills as over
// p · (1 + A exp(−s / λ)) mm of the guide far from it. A and λ calibrated likewise.
inline constexpr double kSteepRefill = 1.5, kSteepRefillLengthMm = 15;
// γ: a typical guided ray's angle to the axis; a zone thinner than L tan γ refills in proportion
// to its depth (its rays cross it before the prism catches them), calibrated likewise.
inline constexpr double kRefillAngleDeg = 10;
double refillLengthMm(double pitchMm, double arcMm);
// x(d, d_before): the fraction of the flux reaching it that a prism of depth `depthMm` extracts,
// the deepest prism before it `deepestBeforeMm` deep (0 for the first), the zone refilled over
// `refillMm` (refillLengthMm).
double prismExtraction(double depthMm, double deepestBeforeMm, double radiusMm, double refillMm);

// The depths (mm, one per prism) for an even luminance. The deepest, the last, is the spec's single
// depth if it gives one, else defaultUniformMaxDepthMm.
// `measuredShare` corrects the model once from a trace of the guide built with the depths this
// function returns without it: measuredShare[i] is the flux prism i sent out as a fraction of
// the flux entering the guide (through its input face). The flux reaching each prism is rebuilt
// from it (with the model's absorption), the prism's efficiency η_i against x(d_i, max d_<i)
// taken from it, and the depths redesigned with η_i · x in place of x. Its size
// must be the prism count and every share > 0 (bin a noisy trace coarser and spread it).
Result<std::vector<double>> uniformPrismDepths(const LightGuideSpec& spec,
                                               const std::vector<double>& measuredShare = {});

// The depth of each of `count` prisms as the spec asks: one value; or control depths spread evenly
// from the first prism to the last and linear between them (two: a ramp; one per prism: the
// depths themselves); or the uniform design.
Result<std::vector<double>> prismDepthsMm(const LightGuideSpec& spec, size_t count);

}  // namespace lampyris::cad
