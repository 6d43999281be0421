// One design traced and scored (design_evaluation.h).
#include "lampyris/run/design_evaluation.h"

#include <chrono>
#include <cmath>
#include <cstring>

#include "design_uniformity.h"
#include "lampyris/regulation/checker.h"
#include "lampyris/run/lamp_check.h"
#include "lampyris/run/scene_regulation.h"

namespace lampyris::app {

namespace {

using regulation::Verdict;
using Clock = std::chrono::steady_clock;

// FNV-1a over raw bytes.
void mix(uint64_t& h, const void* data, size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
}

template <class T>
void mixVector(uint64_t& h, const std::vector<T>& v) {
  const size_t n = v.size();
  mix(h, &n, sizeof n);
  if (n) mix(h, v.data(), n * sizeof(T));
}

// The verdict and its governing item with every LED's flux times s.
struct Judgement {
  Verdict verdict = Verdict::Undecided;
  std::optional<regulation::Governing> governing;
  double z = 1.96;
};

using Judge = std::function<Result<Judgement>(double)>;

Result<Judge> judgeOf(const RunOutcome& run) {
  const Scene& scene = run.scene;
  if (!scene.functions.empty()) {
    LAMPYRIS_ASSIGN_OR_RETURN(LampRegulations regs, lampRegulationsOf(scene));
    return Judge([regs, &run](double s) -> Result<Judgement> {
      FunctionFarFields far = *run.functions;
      far.scaleFluxes(s);
      LAMPYRIS_ASSIGN_OR_RETURN(auto lamp, checkLamp(regs, far));
      const double z = lamp.functions.empty() ? 1.96 : lamp.functions[0].verdicts.z;
      return Judgement{lamp.verdict, regulation::governing(lamp), z};
    });
  }
  LAMPYRIS_ASSIGN_OR_RETURN(regulation::Regulation reg, regulationOf(scene));
  return Judge([reg, &run](double s) -> Result<Judgement> {
    IntensityGrid g = *run.intensity;
    g.scaleFlux(s);
    LAMPYRIS_ASSIGN_OR_RETURN(auto verdicts, regulation::check(reg, g));
    return Judgement{verdicts.verdict, regulation::governing(verdicts), verdicts.z};
  });
}

// The least factor on every flux in [lo, hi] at which the lamp passes with confidence: a scan on a
// log scale for the first passing factor, then bisection to 1e-4 between it and the one before.
// Without a passing factor: the one with the widest margin, and passes = false.
struct ScaleSearch {
  double scale = 1;
  bool passes = false;
  Judgement at;
};

Result<ScaleSearch> leastPassingScale(const Judge& judge, double lo, double hi) {
  constexpr int kScan = 48;
  ScaleSearch best{lo, false, {}};
  double bestMargin = -INFINITY, previous = lo;
  for (int i = 0; i <= kScan; ++i) {
    const double s = lo * std::pow(hi / lo, double(i) / kScan);
    LAMPYRIS_ASSIGN_OR_RETURN(Judgement j, judge(s));
    if (j.verdict == Verdict::Pass) {
      double a = i == 0 ? s : previous, b = s;
      Judgement atB = j;
      while (i > 0 && b / a - 1 > 1e-4) {
        const double m = std::sqrt(a * b);
        LAMPYRIS_ASSIGN_OR_RETURN(Judgement jm, judge(m));
        if (jm.verdict == Verdict::Pass)
          b = m, atB = jm;
        else
          a = m;
      }
      return ScaleSearch{b, true, atB};
    }
    const double margin = j.governing ? j.governing->margin : -INFINITY;
    if (margin > bestMargin) bestMargin = margin, best = {s, false, j};
    previous = s;
  }
  return best;
}

}  // namespace

uint64_t geometryHash(const Scene& scene) {
  uint64_t h = 14695981039346656037ull;
  for (const Part& p : scene.parts) {
    mixVector(h, p.positions);
    mixVector(h, p.normals);
    mixVector(h, p.triangles);
    mixVector(h, p.triangleMaterial);
  }
  return h;
}

DesignEvaluator::DesignEvaluator(std::string scenePath, OptimizeSpec spec, RunOptions base, double minScale,
                                 double maxScale)
    : scenePath_(std::move(scenePath)),
      spec_(std::move(spec)),
      base_(std::move(base)),
      minScale_(minScale),
      maxScale_(maxScale) {}

DesignEvaluator::~DesignEvaluator() = default;

DesignScore DesignEvaluator::evaluate(const YAML::Node& design, const EvaluationLimits& limits) {
  const auto start = Clock::now();
  YAML::Emitter text;
  text << design;
  DesignScore score;
  auto scene = loadSceneText(text.c_str(), scenePath_);
  if (!scene) {
    score.failure = scene.error().toString();
    return score;
  }
  // Only the image most_uniform reads is traced: the others cost time and change nothing.
  const bool uniform = spec_.goal == OptimizeGoal::MostUniform;
  std::erase_if(scene->images, [&](const ImageDetector& im) { return !(uniform && im.name == spec_.image); });
  std::erase_if(scene->illuminance,
                [&](const IlluminanceReceiver& r) { return !(uniform && r.name == spec_.receiver); });
  const uint64_t hash = geometryHash(*scene);
  const bool rebuild = !embree_ || hash != geometryHash_;
  if (rebuild) {
    embree_.reset();
    auto built = EmbreeScene::build(*scene);
    if (!built) {
      score.failure = built.error().toString();
      return score;
    }
    embree_ = std::move(*built);
    geometryHash_ = hash;
  }
  auto scored = this->score(std::move(*scene), limits);
  if (!scored) {
    score.failure = scored.error().toString();
  } else {
    score = *scored;
  }
  score.bvhRebuilt = rebuild;
  score.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return score;
}

Result<DesignScore> DesignEvaluator::score(Scene scene, const EvaluationLimits& limits) {
  RunOptions o = base_;
  o.writeFiles = false;
  o.resume = false;  // a design is traced afresh; --resume replays whole evaluations (optimizer.cpp)
  o.embree = embree_.get();
  o.targetNoise = limits.targetNoise;
  o.maxSeconds = limits.maxSeconds;
  last_ = std::make_unique<RunOutcome>();
  last_->scene = std::move(scene);
  LAMPYRIS_TRY(runSceneInto(*last_, o));
  const RunOutcome& run = *last_;
  DesignScore d;
  d.passes = run.summary.passes;
  d.totalFluxLm = run.scene.totalFluxLm();
  if (spec_.goal == OptimizeGoal::MostUniform) {
    LAMPYRIS_ASSIGN_OR_RETURN(const Uniformity u, spec_.receiver.empty() ? imageUniformity(run.images.at(0))
                                                                         : receiverUniformity(run.illuminance.at(0)));
    d.uniformity = u.value;
    d.uniformitySigma = u.sigma;
    d.objective = -u.value;
    d.sigma = u.sigma;
  }
  if (!run.scene.regulation && run.scene.functions.empty()) {
    if (spec_.goal != OptimizeGoal::MostUniform)
      return makeError(scenePath_, spec_.line,
                       "found no regulation or functions, expected one for " + toString(spec_.goal));
    return d;
  }
  LAMPYRIS_ASSIGN_OR_RETURN(const Judge judge, judgeOf(run));
  if (spec_.goal == OptimizeGoal::LeastFlux) {
    const double lo = std::max(minScale_, 1e-3), hi = std::min(maxScale_, 1e3);
    LAMPYRIS_ASSIGN_OR_RETURN(const ScaleSearch found, leastPassingScale(judge, lo, hi));
    d.fluxScale = found.scale;
    d.totalFluxLm *= found.scale;
    d.verdict = found.at.verdict;
    d.governing = found.at.governing;
    const double halfWidth = d.governing ? d.governing->marginHalfWidth : 0;
    d.sigma = d.totalFluxLm * halfWidth / found.at.z;
    // A design that cannot pass within the flux range scores above every one that can (the
    // range's largest flux), raised by how far its best scale falls short: the search is led
    // toward passing designs, and among failing ones toward the nearest to passing.
    if (!found.passes) {
      const double shortfall = d.governing ? std::max(0.0, -d.governing->margin) : 1;
      d.objective = run.scene.totalFluxLm() * hi * (1 + shortfall);
      d.sigma = run.scene.totalFluxLm() * hi * (d.governing ? d.governing->marginHalfWidth / found.at.z : 0);
      return d;
    }
    d.objective = d.totalFluxLm;
    return d;
  }
  LAMPYRIS_ASSIGN_OR_RETURN(const Judgement j, judge(1));
  d.verdict = j.verdict;
  d.governing = j.governing;
  if (spec_.goal == OptimizeGoal::MostMargin) {
    d.objective = j.governing ? -j.governing->margin : INFINITY;
    d.sigma = j.governing ? j.governing->marginHalfWidth / j.z : 0;
  }
  return d;
}

}  // namespace lampyris::app
