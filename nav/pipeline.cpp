#include "nav/pipeline.hpp"

#include "nav/analysis/impulse.hpp"
#include "nav/analysis/prefilter.hpp"
#include "nav/attitude/alignment.hpp"
#include "nav/attitude/fusion.hpp"
#include "nav/attitude/rotation.hpp"
#include "nav/filters/estimators.hpp"
#include "nav/ins/sample_clock.hpp"
#include "nav/zupt/detector.hpp"

#include <algorithm>
#include <deque>
#include <future>
#include <optional>
#include <thread>
#include <utility>

namespace footnav {

const char* estimatorName(EstimatorId id) {
  switch (id) {
    case EstimatorId::Ins:
      return "ins";
    case EstimatorId::Kf:
      return "kf";
    case EstimatorId::Oekf:
      return "oekf";
  }
  return "?";
}

struct Pipeline::Impl {
  Impl(const PipelineConfig& c, const StartPose& s, double rate)
      : cfg(c),
        start(s),
        rateHz(rate > 0.0 ? rate : 100.0),
        detector(c.detector, c.gravity, rateHz),
        fusion(c.fusion, c.gravity),
        ins(c.gravity),
        kf(c.kf, c.magAiding, c.gravity),
        oekf(c.kf, c.oekf, c.magAiding, c.gravity),
        impulses(c.impulse, c.gravity) {
    if (c.prefilter.enabled) denoiser.emplace(c.prefilter, rateHz);
  }

  /// The prefilter (live variant, fixed delay) feeds the detector; results
  /// carry the delayed samples' own t, so nothing is mixed (issue: prefilter).
  /// Impulse rejection first (one sample of delay), then the denoiser.
  void feed(const ImuSample& s, std::vector<NavEpoch>& out) {
    cleaned.clear();
    impulses.push(s, cleaned);
    for (const ImuSample& c : cleaned) denoise(c, out);
  }

  void denoise(const ImuSample& s, std::vector<NavEpoch>& out) {
    if (!denoiser) {
      detectAndRun(s, out);
      return;
    }
    filtered.clear();
    denoiser->push(s, filtered);
    for (const ImuSample& f : filtered) detectAndRun(f, out);
  }

  void detectAndRun(const ImuSample& s, std::vector<NavEpoch>& out) {
    detector.push(s);
    pending.push_back(s);
    drain(out);
  }

  void finish(std::vector<NavEpoch>& out) {
    cleaned.clear();
    impulses.finish(cleaned);
    for (const ImuSample& c : cleaned) denoise(c, out);
    if (denoiser) {
      filtered.clear();
      denoiser->finish(filtered);
      for (const ImuSample& f : filtered) detectAndRun(f, out);
    }
    detector.finish();
    drain(out);
    if (!alignment.done) align(out);
  }

  void drain(std::vector<NavEpoch>& out) {
    DetectorStats st;
    while (detector.pop(st)) {
      const ImuSample s = pending.front();
      pending.pop_front();
      if (alignment.done) {
        run(s, st, out);
      } else {
        collect(s, st, out);
      }
    }
  }

  // Alignment waits for the still start (1.3): it ends at the first moving
  // sample, or after maxSeconds.
  void collect(const ImuSample& s, const DetectorStats& st, std::vector<NavEpoch>& out) {
    const bool still = st.stance && s.gyr.norm() < cfg.alignment.motionGyro;
    if (still && stillCount == held.size()) ++stillCount;
    held.emplace_back(s, st);
    const double span = held.back().first.t - held.front().first.t;
    if (!still || span >= cfg.alignment.maxSeconds) align(out);
  }

  void align(std::vector<NavEpoch>& out) {
    if (held.empty()) return;
    std::vector<ImuSample> still;
    const std::size_t n = std::max<std::size_t>(1, stillCount);
    still.reserve(n);
    for (std::size_t i = 0; i < n; ++i) still.push_back(held[i].first);
    alignment = alignStill(still, cfg.alignment, start.headingDeg);
    EstimatorInit init;
    init.alignment = alignment;
    init.position = start.position;
    init.rateHz = rateHz;
    init.gravity = cfg.gravity;
    init.declinationRad = cfg.alignment.declinationDeg * kDegToRad;
    fusion.reset(alignment.q, alignment.gyroBias, alignment.magFieldUt, alignment.magDipDeg,
                 init.declinationRad);
    ins.reset(init);
    kf.reset(init);
    oekf.reset(init);
    for (const auto& [s, st] : held) run(s, st, out);
    held.clear();
  }

  void run(const ImuSample& s, const DetectorStats& st, std::vector<NavEpoch>& out) {
    double dt = first ? 0.0 : s.t - lastT;
    if (first) clock.restart(s.t);
    first = false;
    const double prevT = lastT;
    lastT = s.t;
    const double nominal = 1.0 / rateHz;
    const bool irregular =
        dt > 0.0 && (dt < cfg.dtMinFactor * nominal || dt > cfg.dtMaxFactor * nominal);
    if (irregular) ++clamped;
    if (dt > cfg.gapSeconds) {  // never integrated (PipelineConfig::gapSeconds)
      ++counters.gaps;
      counters.gapSeconds += dt;
      counters.longestGapSeconds = std::max(counters.longestGapSeconds, dt);
      if (!bridging) heldFrom = prevT;
      bridging = true;
    }
    if (bridging) {
      if (!st.stance) {
        hold(s, st, irregular, out);
        return;
      }
      // The first stance after the gap: every estimator resumes here.
      counters.heldSeconds += s.t - heldFrom;
      bridging = false;
      GapResume g;
      g.t = s.t;
      g.up = s.acc;
      g.speedSigma = cfg.gapSpeedSigma;
      g.yawRateSigma = cfg.gapYawRateSigma;
      const Quat level = relevelKeepingYaw(fusion.attitude(), s.acc);
      if (alignment.magFieldUt > 0.0 && s.hasMag() &&
          magneticGate(level, s.mag, alignment.magFieldUt, alignment.magDipDeg,
                       cfg.magAiding.fieldTolerance, cfg.magAiding.dipToleranceDeg)) {
        g.turn = magneticYawError(level, s.mag, cfg.alignment.declinationDeg * kDegToRad);
        g.mag = s.mag;
        g.declinationRad = cfg.alignment.declinationDeg * kDegToRad;
      }
      ins.resumeAfterGap(g);
      fusion.setAttitude(Eigen::AngleAxisd(g.turn, Vec3::UnitZ()) * level);
      pendingResume = g;
      dt = 0.0;
      clock.restart(s.t);
    } else if (cfg.regularClock && dt > 0.0) {
      dt = clock.step(s.t);
    }
    dt = std::clamp(dt, 0.0, cfg.maxStepSeconds);

    StepContext ctx;
    ctx.stance = st.stance;
    if (prevStance && !st.stance) endStance();
    stanceSamples = (st.stance && prevStance) ? stanceSamples + 1 : 0;
    prevStance = st.stance;
    ctx.stanceSamples = stanceSamples;
    ctx.recentStanceSamples = recentStance;
    ctx.fusionBefore = fusion.attitude();
    fusion.update(s, dt, st.stance);
    ctx.fusionAfter = fusion.attitude();

    ins.step(s, dt, ctx);

    NavEpoch& e = out.emplace_back();  // filled in place: an epoch is ~700 bytes
    e.t = s.t;
    e.detector = st;
    e.fusion = ctx.fusionAfter;
    e.est[0] = ins.state();
    e.info[0] = ins.info();
    e.dtClamped = irregular;
    staged.push_back({s, dt, ctx, Staged::Kind::Step, pendingResume});  // KF, OEKF: flush()
    pendingResume.reset();
  }

  /// The stance that just ended joins the recent ones (StepContext::recentStanceSamples).
  void endStance() {
    stanceLengths.push_back(stanceSamples + 1);
    if (stanceLengths.size() > 5) stanceLengths.pop_front();
    recentStance = stanceLengths.size() == 5 ? medianOfRecent(stanceLengths) : 0;
  }

  /// A sample in or after a gap, before the next stance: nothing moves.
  void hold(const ImuSample& s, const DetectorStats& st, bool irregular,
            std::vector<NavEpoch>& out) {
    if (prevStance) endStance();  // a gap cuts it short: what it was counts
    stanceSamples = 0;
    prevStance = false;
    NavEpoch& e = out.emplace_back();
    e.t = s.t;
    e.detector = st;
    e.fusion = fusion.attitude();
    e.est[0] = ins.state();
    e.info[0] = UpdateInfo{};
    e.dtClamped = irregular;
    e.gap = true;
    staged.push_back({s, 0.0, StepContext{}, Staged::Kind::Hold, std::nullopt});
  }

  /// Runs the KF and the OEKF over the staged steps, whose epochs are the
  /// last staged.size() of `out`. Given the detector and fusion outputs the
  /// two filters share nothing, so over a long block the KF runs on a second
  /// thread; each filter sees its steps in order, so the result is the same.
  void flush(std::vector<NavEpoch>& out) {
    const std::size_t n = staged.size();
    if (n == 0) return;
    NavEpoch* epochs = out.data() + (out.size() - n);
    // Each filter over the block in order; `take(i, est)` stores its result.
    const auto runFilter = [this, n](KfEstimator& est, const auto& take) {
      for (std::size_t i = 0; i < n; ++i) {
        const Staged& st = staged[i];
        if (st.kind == Staged::Kind::Step) {
          if (st.resume) est.resumeAfterGap(*st.resume);
          est.step(st.sample, st.dt, st.ctx);
        }
        take(i, est);
      }
    };
    const auto intoEpochs = [epochs](std::size_t column) {
      return [epochs, column](std::size_t i, const KfEstimator& est) {
        epochs[i].est[column] = est.state();
        epochs[i].info[column] = est.info();
      };
    };
    if (parallel && n >= kParallelBlock) {
      // The KF's results go to a buffer of their own and are copied after:
      // written straight into the epochs, the cache lines the two columns
      // share would bounce between the cores at every epoch.
      kfOut.resize(n);
      auto side = std::async(std::launch::async, [&] {
        runFilter(kf, [this](std::size_t i, const KfEstimator& est) {
          kfOut[i] = {est.state(), est.info()};
        });
      });
      runFilter(oekf, intoEpochs(2));
      side.get();
      for (std::size_t i = 0; i < n; ++i) {
        epochs[i].est[1] = kfOut[i].first;
        epochs[i].info[1] = kfOut[i].second;
      }
    } else {
      runFilter(kf, intoEpochs(1));
      runFilter(oekf, intoEpochs(2));
    }
    staged.clear();
  }

  PipelineConfig cfg;
  StartPose start;
  double rateHz;
  ZuptDetector detector;
  AttitudeFusion fusion;
  InsEstimator ins;
  KfEstimator kf;
  OekfEstimator oekf;
  Alignment alignment;
  analysis::ImpulseFilter impulses;
  std::optional<analysis::SlidingDenoiser> denoiser;
  std::vector<ImuSample> cleaned;
  std::vector<ImuSample> filtered;
  std::deque<ImuSample> pending;
  std::vector<std::pair<ImuSample, DetectorStats>> held;
  std::size_t stillCount = 0;
  bool first = true;
  double lastT = 0.0;
  SampleClock clock{1.0 / rateHz};
  bool prevStance = false;
  std::size_t stanceSamples = 0;
  std::deque<std::size_t> stanceLengths;  ///< samples, the last five stances
  std::size_t recentStance = 0;           ///< their median once there are five
  std::size_t clamped = 0;
  RunCounters counters;
  bool bridging = false;
  double heldFrom = 0.0;
  std::optional<GapResume> pendingResume;

  struct Staged {
    enum class Kind : std::uint8_t { Step, Hold };
    ImuSample sample;
    double dt;
    StepContext ctx;
    Kind kind = Kind::Step;
    std::optional<GapResume> resume;  ///< resume after a gap before this step
  };
  /// Below this a second thread costs more than it saves (~20 us to start,
  /// ~0.4 us of filter per sample).
  static constexpr std::size_t kParallelBlock = 256;
  std::vector<Staged> staged;
  std::vector<std::pair<EstimatorState, UpdateInfo>> kfOut;
  bool parallel = std::thread::hardware_concurrency() > 1;
};

Pipeline::Pipeline(const PipelineConfig& cfg, const StartPose& start, double nominalRateHz)
    : m_impl(std::make_unique<Impl>(cfg, start, nominalRateHz)) {}

Pipeline::~Pipeline() = default;

void Pipeline::push(const ImuSample& s, std::vector<NavEpoch>& out) {
  m_impl->feed(s, out);
  m_impl->flush(out);
}

void Pipeline::push(std::span<const ImuSample> samples, std::vector<NavEpoch>& out) {
  for (const ImuSample& s : samples) m_impl->feed(s, out);
  m_impl->flush(out);
}

void Pipeline::finish(std::vector<NavEpoch>& out) {
  m_impl->finish(out);
  m_impl->flush(out);
}

void Pipeline::setParallel(bool on) { m_impl->parallel = on; }

const PipelineConfig& Pipeline::config() const { return m_impl->cfg; }
const Alignment& Pipeline::alignment() const { return m_impl->alignment; }
std::size_t Pipeline::latencySamples() const {
  return m_impl->detector.latency() + (m_impl->denoiser ? m_impl->denoiser->delaySamples() : 0) +
         (m_impl->cfg.impulse.enabled ? 1 : 0);
}
std::size_t Pipeline::impulsesReplaced() const { return m_impl->impulses.replaced(); }
std::size_t Pipeline::clampedSteps() const { return m_impl->clamped; }
RunCounters Pipeline::counters() const {
  RunCounters c = m_impl->counters;
  c.watchdogActions = m_impl->detector.watchdogActions();
  c.longestNoStanceSeconds = m_impl->detector.longestNoStanceSeconds();
  c.headingRecoveries[static_cast<std::size_t>(EstimatorId::Kf)] = m_impl->kf.headingRecoveries();
  c.headingRecoveries[static_cast<std::size_t>(EstimatorId::Oekf)] =
      m_impl->oekf.headingRecoveries();
  return c;
}

}  // namespace footnav
