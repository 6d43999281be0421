#include "lampyris/run/lamp_check.h"

#include "lampyris/run/scene_regulation.h"

namespace lampyris::app {

using namespace lampyris::regulation;

Result<LampRegulations> lampRegulationsOf(const Scene& scene) {
  if (scene.functions.empty())
    return Error{scene.path, 0, 0, "found no `functions:` block, expected one for a lamp of several functions"};
  LampRegulations regs;
  for (const lampyris::LampFunction& f : scene.functions) {
    auto reg = loadRegulationOf(f.regulation, scene.path);
    if (!reg) return reg.error().withContext("function '" + f.name + "'");
    if (Status covered = gridCoversRegulation(scene, *reg); !covered)
      return covered.error().withContext("function '" + f.name + "'");
    regs.functions.push_back({f.name, std::move(*reg)});
  }
  regs.ratios = findRatioPairs(regs.functions);
  return regs;
}

namespace {

// One function's check, and with "D" lamps its minima with each lamp failed.
Result<FunctionVerdicts> checkFunction(const LampRegulations& regs, const FunctionFarFields& far,
                                       const std::vector<IntensityGrid>& grids, size_t f, const CheckOptions& options) {
  FunctionVerdicts out;
  out.name = regs.functions[f].name;
  LAMPYRIS_ASSIGN_OR_RETURN(out.verdicts, check(regs.functions[f].regulation, grids[f], options));
  const Regulation minima = minimaOnly(regs.functions[f].regulation);
  for (size_t l = 0; l < far.dLampCount(f); ++l) {
    LAMPYRIS_ASSIGN_OR_RETURN(Verdicts v, check(minima, far.failedLampGrid(f, l), options));
    out.failedLamps.emplace_back(far.dLampName(f, l), std::move(v));
  }
  return out;
}

Result<RatioResult> checkPairing(const RatioPairing& p, const LampRegulations& regs, const FunctionFarFields& far,
                                 const std::vector<IntensityGrid>& grids, const CheckOptions& options) {
  const DifferenceGrid difference = [&](double k) {
    std::vector<BinEstimate> out;
    for (const BinMean& b : far.difference(p.numerator, p.denominator, k)) out.push_back({b.value, b.sigma});
    return out;
  };
  LAMPYRIS_ASSIGN_OR_RETURN(RatioResult r,
                            checkRatio(p.rule, grids[p.numerator], grids[p.denominator], difference, options));
  r.numeratorName = regs.functions[p.numerator].name;
  r.denominatorName = regs.functions[p.denominator].name;
  return r;
}

}  // namespace

Result<LampVerdicts> checkLamp(const LampRegulations& regs, const FunctionFarFields& far, const CheckOptions& options) {
  // Each function's far field recombined once, for its check and every ratio it is in.
  std::vector<IntensityGrid> grids;
  for (size_t f = 0; f < regs.functions.size(); ++f) grids.push_back(far.grid(f));
  std::vector<FunctionVerdicts> functions;
  for (size_t f = 0; f < regs.functions.size(); ++f) {
    LAMPYRIS_ASSIGN_OR_RETURN(FunctionVerdicts v, checkFunction(regs, far, grids, f, options));
    functions.push_back(std::move(v));
  }
  std::vector<RatioResult> ratios;
  for (const RatioPairing& p : regs.ratios) {
    LAMPYRIS_ASSIGN_OR_RETURN(RatioResult r, checkPairing(p, regs, far, grids, options));
    ratios.push_back(std::move(r));
  }
  return combineLamp(std::move(functions), std::move(ratios));
}

std::function<bool(const FunctionFarFields&)> makeLampStopRule(LampRegulations regs, CheckOptions options) {
  return [regs = std::move(regs), options](const FunctionFarFields& far) {
    const auto lamp = checkLamp(regs, far, options);
    return lamp.ok() && allDecided(*lamp);
  };
}

}  // namespace lampyris::app
