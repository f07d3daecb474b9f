// simulate(): plans the walk (gait_plan), evaluates the analytic trajectory
// at every sample instant (trajectory), adds the sensor errors
// (sensor_model) and the injected faults. Every random choice has its own
// stream so switching one fault on does not change the others' draws.
#include "nav/sim/simulator.hpp"

#include "nav/sim/gait_plan.hpp"
#include "nav/sim/random.hpp"
#include "nav/sim/sensor_model.hpp"
#include "nav/sim/trajectory.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#ifndef FOOTNAV_VERSION
#define FOOTNAV_VERSION "0.1.0"  // keep in step with project(VERSION) in CMakeLists.txt
#endif

namespace footnav::sim {
namespace {

enum Stream : std::uint64_t {
  kNoiseStream = 1,
  kMagNoiseStream,
  kSpikeStream,
  kSlipStream,
  kLostStream,
  kJitterStream,
  kMagFieldStream,
  kSkidStream,
  kCalibStream,
  kWobbleStream,
  kShockStream,
  kGapStream,
};

constexpr double kSlipMaxAcc = 0.45;        ///< m/s^2, peak slide acceleration
constexpr double kMinJerkPeakVel = 1.875;   ///< peak of d/dtau of the minimum-jerk profile
constexpr double kMinJerkPeakAcc = 5.7735;  ///< peak of d2/dtau2 (10/sqrt(3))
constexpr std::size_t kMaxSamples = 50'000'000;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("simulate: " + what);
}

bool finiteNonNeg(double x) { return std::isfinite(x) && x >= 0.0; }
bool finitePos(double x) { return std::isfinite(x) && x > 0.0; }

void validateGait(const GaitConfig& g) {
  require(finitePos(g.strideLength), "gait.strideLength must be > 0 m");
  require(finitePos(g.strideTime), "gait.strideTime must be > 0 s");
  require(g.stanceFraction > 0.0 && g.stanceFraction < 1.0,
          "gait.stanceFraction must be between 0 and 1");
  if (g.running) {
    require(finitePos(g.runStrideLength), "gait.runStrideLength must be > 0 m");
    require(finitePos(g.runStrideTime), "gait.runStrideTime must be > 0 s");
    require(g.runStanceFraction > 0.0 && g.runStanceFraction < 1.0,
            "gait.runStanceFraction must be between 0 and 1");
  }
  require(finiteNonNeg(g.turnInPlaceSeconds), "gait.turnInPlaceSeconds must be >= 0 s");
  require(finiteNonNeg(g.swingHeight), "gait.swingHeight must be >= 0 m");
  for (double deg : {g.heelOffPitchDeg, g.swingRollDeg, g.mountRollDeg, g.mountPitchDeg,
                     g.strikePitchDeg, g.toeOffPitchDeg}) {
    require(std::isfinite(deg) && std::abs(deg) < 80.0, "gait angles must be within +-80 deg");
  }
  for (double f :
       {g.loadingFraction, g.heelRiseFraction, g.runLoadingFraction, g.runHeelRiseFraction}) {
    require(std::isfinite(f) && f >= 0.0 && f < 0.7, "gait roll fractions must be in [0, 0.7)");
  }
  require(g.loadingFraction + g.heelRiseFraction < 0.9 &&
              g.runLoadingFraction + g.runHeelRiseFraction < 0.9,
          "gait: loading + heel-rise fractions must leave some foot flat (< 0.9)");
  for (double x : {g.heelLeverM, g.toeLeverM, g.imuHeightM, g.stanceJitterMm, g.stanceJitterDeg,
                   g.shockG, g.shockRateDps}) {
    require(finiteNonNeg(x), "gait levers, jitter and shock must be finite and >= 0");
  }
  require(g.stanceJitterMm <= 20.0 && g.stanceJitterDeg <= 10.0,
          "gait: stance jitter at most 20 mm / 10 deg");
  require(finitePos(g.shockHz) && g.shockHz <= 1000.0, "gait.shockHz must be in (0, 1000] Hz");
  require(finitePos(g.shockDecayMs) && g.shockDecayMs <= 200.0,
          "gait.shockDecayMs must be in (0, 200] ms");
  require(std::isfinite(g.climbPerStride) && std::abs(g.climbPerStride) <= 1.0,
          "gait.climbPerStride must be within +-1 m");
}

void validateNoise(const NoiseModel& n) {
  for (double x : {n.accNoiseDensity,
                   n.gyrNoiseDensity,
                   n.accBiasInstability,
                   n.gyrBiasInstability,
                   n.biasCorrelationTime,
                   n.accRandomWalk,
                   n.gyrRandomWalk,
                   n.accTurnOnBias,
                   n.gyrTurnOnBias,
                   n.accQuantum,
                   n.gyrQuantum,
                   n.accRange,
                   n.gyrRange,
                   n.magRange,
                   n.magNoise,
                   n.accScaleFactor,
                   n.gyrScaleFactor,
                   n.accMisalignment,
                   n.gyrMisalignment,
                   n.gyrGSensitivity}) {
    require(finiteNonNeg(x), "noise model terms must be finite and >= 0");
  }
}

void validateFaults(const FaultConfig& f) {
  require(f.spikes >= 0 && f.slips >= 0 && f.skids >= 0 && f.lostSamples >= 0 &&
              f.magDisturbances >= 0 && f.gaps >= 0,
          "fault counts must be >= 0");
  for (double x : {f.spikeAcc, f.spikeGyr, f.slipSpeed, f.skidDistance, f.jitterUs,
                   f.magDisturbanceUt, f.spikeAccMin, f.spikeGyrMin, f.slipDistance, f.clipAccG,
                   f.clipGyrDps, f.gapSeconds, f.gapMinSeconds}) {
    require(finiteNonNeg(x), "fault amplitudes must be finite and >= 0");
  }
  require(f.spikeSamples >= 1 && f.spikeSamples <= 100, "spike_len must be between 1 and 100");
  require(f.spikeAccMin <= f.spikeAcc && f.spikeGyrMin <= f.spikeGyr,
          "spike minimum amplitudes must not exceed spike_acc / spike_gyr");
  require(f.slipDistance <= 1.0, "slip_m must be at most 1 m");
  require(f.gaps == 0 ||
              (f.gapMinSeconds > 0.0 && f.gapMinSeconds <= f.gapSeconds && f.gapSeconds <= 3600.0),
          "gaps need 0 < gap_min_s <= gap_s <= 3600 s");
}

void validate(const SimConfig& c) {
  require(std::isfinite(c.rateHz) && c.rateHz >= 1.0 && c.rateHz <= 100000.0,
          "rateHz must be between 1 and 100000");
  require(finiteNonNeg(c.stillSeconds), "stillSeconds must be >= 0");
  require(c.laps >= 1 && c.laps <= 100000, "laps must be between 1 and 100000");
  require(finiteNonNeg(c.magneticFieldUt) && std::isfinite(c.magneticDipDeg),
          "magnetic field and dip must be finite (field >= 0)");
  validateGait(c.gait);
  validateNoise(c.noise);
  validateFaults(c.faults);
}

/// The waypoints to walk: named or given, repeated `laps` times (closed
/// routes go round again, open ones back and forth), repeats dropped.
std::vector<Checkpoint> routeOf(const SimConfig& c) {
  const std::vector<Checkpoint> base = c.waypoints.empty() ? namedRoute(c.route) : c.waypoints;
  for (std::size_t i = 0; i < base.size(); ++i) {
    require(std::isfinite(base[i].x) && std::isfinite(base[i].y),
            "waypoint " + std::to_string(i + 1) + " is not a finite point");
  }
  std::vector<Checkpoint> out;
  auto add = [&out](const Checkpoint& p) {
    if (out.empty() || std::hypot(p.x - out.back().x, p.y - out.back().y) > 1e-6) out.push_back(p);
  };
  for (const Checkpoint& p : base) add(p);
  require(out.size() >= 2, "the route needs at least two distinct waypoints (got " +
                               std::to_string(out.size()) + ")");
  const std::vector<Checkpoint> lap = out;
  const bool closed = std::hypot(lap.front().x - lap.back().x, lap.front().y - lap.back().y) < 1e-6;
  for (int l = 1; l < c.laps; ++l) {
    if (closed || l % 2 == 0) {
      for (const Checkpoint& p : lap) add(p);
    } else {
      for (auto it = lap.rbegin(); it != lap.rend(); ++it) add(*it);
    }
  }
  return out;
}

std::string number(double x) {
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return ec == std::errc() ? std::string(buf.data(), end) : std::to_string(x);
}

/// Intermediate stances (not the still periods at either end) by phase index.
std::vector<std::size_t> innerStances(const std::vector<Phase>& phases) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 1; i + 1 < phases.size(); ++i) {
    if (phases[i].kind == Phase::Kind::Stance) idx.push_back(i);
  }
  return idx;
}

/// k distinct picks out of `items` (partial Fisher-Yates), returned sorted.
template <typename T>
std::vector<T> pick(std::vector<T> items, std::size_t k, Rng& rng) {
  k = std::min(k, items.size());
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = i + static_cast<std::size_t>(rng.below(items.size() - i));
    std::swap(items[i], items[j]);
  }
  items.resize(k);
  std::sort(items.begin(), items.end());
  return items;
}

/// Slips: the foot slides over the middle 80 % of chosen stances, with a
/// minimum-jerk displacement whose peak acceleration stays under kSlipMaxAcc.
void applySlips(std::vector<Phase>& phases, const FaultConfig& f, std::uint64_t seed,
                FaultRecord& rec) {
  if (f.slips <= 0) return;
  Rng rng(seed, kSlipStream);
  for (std::size_t i : pick(innerStances(phases), static_cast<std::size_t>(f.slips), rng)) {
    Phase& ph = phases[i];
    const double dur = ph.t1 - ph.t0;
    const double ts = 0.8 * dur;
    const double dMax =
        std::min(f.slipSpeed * ts / kMinJerkPeakVel, kSlipMaxAcc * ts * ts / kMinJerkPeakAcc);
    const double d = f.slipDistance > 0.0 ? rng.uniform(f.slipDistance / 3.0, f.slipDistance)
                                          : dMax * rng.uniform(0.7, 1.0);
    const double dir = rng.uniform(-kPi, kPi);
    ph.dp = Vec3(std::cos(dir), std::sin(dir), 0.0) * d;
    ph.slideT0 = ph.t0 + 0.1 * dur;
    ph.slideT1 = ph.t1 - 0.1 * dur;
    rec.slips.push_back({ph.slideT0, ph.slideT1, ph.dp});
  }
  chainPositions(phases);
}

/// Skids: a quick slide just after heel strike along the walking direction
/// (FaultConfig::skids), in stances that do not already slip.
void applySkids(std::vector<Phase>& phases, const FaultConfig& f, std::uint64_t seed,
                FaultRecord& rec) {
  if (f.skids <= 0) return;
  constexpr double kSkidSeconds = 0.2;
  constexpr double kSkidDelay = 0.05;  ///< s after heel strike
  Rng rng(seed, kSkidStream);
  std::vector<std::size_t> free;
  for (std::size_t i : innerStances(phases)) {
    const Phase& ph = phases[i];
    if (ph.dp.isZero(0.0) && ph.t1 - ph.t0 > kSkidSeconds + 2.0 * kSkidDelay) free.push_back(i);
  }
  for (std::size_t i : pick(free, static_cast<std::size_t>(f.skids), rng)) {
    Phase& ph = phases[i];
    const double d = f.skidDistance * rng.uniform(0.7, 1.0);
    const double dir = ph.yaw0 + rng.uniform(-0.35, 0.35);
    ph.dp = Vec3(std::cos(dir), std::sin(dir), 0.0) * d;
    ph.slideT0 = ph.t0 + kSkidDelay;
    ph.slideT1 = ph.slideT0 + kSkidSeconds;
    rec.slips.push_back({ph.slideT0, ph.slideT1, ph.dp});
  }
  chainPositions(phases);
}

struct MagEvent {
  double t0 = 0.0;
  double t1 = 0.0;
  Vec3 field = Vec3::Zero();  ///< uT, nav frame (a fixed local source)
};

/// 2-5 s segments after the initial still period, not overlapping.
std::vector<MagEvent> planMagEvents(const SimConfig& c, double duration, FaultRecord& rec) {
  std::vector<MagEvent> ev;
  if (!c.magnetometer || c.faults.magDisturbances <= 0) return ev;
  Rng rng(c.seed, kMagFieldStream);
  const double lo = std::min(c.stillSeconds, 0.5 * duration);
  for (int n = 0; n < c.faults.magDisturbances; ++n) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const double len = std::min(rng.uniform(2.0, 5.0), 0.5 * (duration - lo));
      const double t0 = rng.uniform(lo, std::max(lo, duration - len));
      const bool free = std::none_of(ev.begin(), ev.end(), [&](const MagEvent& e) {
        return t0 < e.t1 + 0.5 && t0 + len > e.t0 - 0.5;
      });
      if (!free || len <= 0.0) continue;
      ev.push_back({t0, t0 + len, rng.unitVector() * c.faults.magDisturbanceUt});
      break;
    }
  }
  std::sort(ev.begin(), ev.end(), [](const MagEvent& a, const MagEvent& b) { return a.t0 < b.t0; });
  for (const MagEvent& e : ev) rec.magDisturbances.emplace_back(e.t0, e.t1);
  return ev;
}

/// Weight of a disturbance at t: smooth 0.3 s ramps in and out.
double magWeight(const MagEvent& e, double t) {
  constexpr double kRamp = 0.3;
  auto smooth = [](double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
  };
  return smooth((t - e.t0) / kRamp) * smooth((e.t1 - t) / kRamp);
}

struct Spike {
  std::size_t k = 0;  ///< sample index
  Vec3 acc = Vec3::Zero();
  Vec3 gyr = Vec3::Zero();
};

/// Spikes: accel and gyro errors of 1..spikeSamples samples at random
/// samples inside inner stances (or anywhere between the first and the last
/// stride with spikeAnywhere), sorted by sample.
std::vector<Spike> planSpikes(std::size_t n, const std::vector<Phase>& phases, const SimConfig& c,
                              std::vector<char>& spiked) {
  std::vector<Spike> out;
  const FaultConfig& f = c.faults;
  if (f.spikes <= 0) return out;
  std::vector<std::size_t> stances = innerStances(phases);
  if (stances.empty()) stances = {0};
  std::vector<std::size_t> candidates;
  auto addSpan = [&](double t0, double t1) {
    const auto k0 = static_cast<std::size_t>(std::floor(t0 * c.rateHz)) + 1;
    const auto k1 = static_cast<std::size_t>(std::ceil(t1 * c.rateHz));
    for (std::size_t k = k0; k < k1 && k < n; ++k) candidates.push_back(k);
  };
  if (f.spikeAnywhere && phases.size() > 2) {
    addSpan(phases[1].t0, phases[phases.size() - 2].t1);
  } else {
    for (std::size_t i : stances) addSpan(phases[i].t0, phases[i].t1);
  }
  Rng rng(c.seed, kSpikeStream);
  for (std::size_t k : pick(candidates, static_cast<std::size_t>(f.spikes), rng)) {
    const Vec3 dirAcc = rng.unitVector();
    const Vec3 dirGyr = rng.unitVector();
    const std::size_t len =
        f.spikeSamples > 1 ? 1 + static_cast<std::size_t>(rng.below(f.spikeSamples)) : 1;
    for (std::size_t j = 0; j < len && k + j < n; ++j) {
      const double a = f.spikeAccMin > 0.0 ? rng.uniform(f.spikeAccMin, f.spikeAcc) : f.spikeAcc;
      const double g = f.spikeGyrMin > 0.0 ? rng.uniform(f.spikeGyrMin, f.spikeGyr) : f.spikeGyr;
      out.push_back({k + j, dirAcc * a, dirGyr * g});
      spiked[k + j] = 1;
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Spike& a, const Spike& b) { return a.k < b.k; });
  return out;
}

/// What SamplePlan::removed says of a sample.
enum SampleFate : char { kKeep = 0, kLost = 1, kGapDrop = 2, kGapNan = 3 };

struct Jump {
  std::size_t k = 0;     ///< first sample after the jump
  double seconds = 0.0;  ///< added to the log's clock from k on
};

/// Gaps: gapMinSeconds..gapSeconds long, between the first stride's start
/// and the last stride's end, at least 2 s apart. Marks `removed` (Drop,
/// Nan) or adds a clock jump.
void planGaps(std::size_t n, const std::vector<Phase>& phases, const SimConfig& c,
              std::vector<char>& removed, std::vector<Jump>& jumps, FaultRecord& rec) {
  const FaultConfig& f = c.faults;
  if (f.gaps <= 0 || phases.size() < 3) return;
  Rng rng(c.seed, kGapStream);
  const double lo = phases[1].t0 + 0.5;
  const double hi = phases[phases.size() - 2].t1 - 0.5;
  std::vector<FaultRecord::Gap> gaps;
  for (int g = 0; g < f.gaps; ++g) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const double len = rng.uniform(f.gapMinSeconds, f.gapSeconds);
      const double t0 = rng.uniform(lo, std::max(lo, hi - len));
      auto kind = f.gapKind;
      if (kind == FaultConfig::GapKind::Mixed) {
        kind = static_cast<FaultConfig::GapKind>(rng.below(3));
      }
      if (t0 + len > hi) continue;
      const bool free = std::none_of(gaps.begin(), gaps.end(), [&](const FaultRecord::Gap& e) {
        return t0 < e.t0 + e.seconds + 2.0 && t0 + len > e.t0 - 2.0;
      });
      if (!free) continue;
      gaps.push_back({t0, len, kind, 0, 0});
      break;
    }
  }
  std::sort(gaps.begin(), gaps.end(),
            [](const FaultRecord::Gap& a, const FaultRecord::Gap& b) { return a.t0 < b.t0; });
  for (FaultRecord::Gap& g : gaps) {
    const auto k0 = static_cast<std::size_t>(std::ceil(g.t0 * c.rateHz));
    g.t0 = static_cast<double>(k0) / c.rateHz;
    g.firstSeq = k0;
    if (g.kind == FaultConfig::GapKind::Jump) {
      jumps.push_back({k0, g.seconds});
    } else {
      const auto count = static_cast<std::size_t>(std::lround(g.seconds * c.rateHz));
      for (std::size_t k = k0; k < k0 + count && k + 1 < n; ++k) {
        removed[k] = g.kind == FaultConfig::GapKind::Drop ? kGapDrop : kGapNan;
        ++g.samples;
      }
    }
    rec.gaps.push_back(g);
  }
}

/// A heel strike's ringing: body-frame acceleration and rate amplitudes.
struct Shock {
  double t = 0.0;
  Vec3 acc = Vec3::Zero();  ///< m/s^2 peak, body
  Vec3 gyr = Vec3::Zero();  ///< rad/s peak, body
};

/// One shock per walking heel strike (a stance after a swing that lifted the
/// foot more than a turn in place does).
std::vector<Shock> planShocks(const std::vector<Phase>& phases, const SimConfig& c,
                              FaultRecord& rec) {
  std::vector<Shock> out;
  const GaitConfig& g = c.gait;
  if (g.shockG <= 0.0 && g.shockRateDps <= 0.0) return out;
  Rng rng(c.seed, kShockStream);
  for (std::size_t i = 1; i < phases.size(); ++i) {
    const Phase& prev = phases[i - 1];
    if (phases[i].kind != Phase::Kind::Stance || prev.kind != Phase::Kind::Swing ||
        prev.lift <= 0.04) {
      continue;
    }
    const Vec3 dirA = Vec3(-0.5 + 0.2 * rng.normal(), 0.2 * rng.normal(), 1.0).normalized();
    const Vec3 dirG = Vec3(0.3 * rng.normal(), 1.0, 0.3 * rng.normal()).normalized();
    const double a = g.shockG * kStandardGravity * rng.uniform(0.5, 1.0);
    const double w = g.shockRateDps * kDegToRad * rng.uniform(0.5, 1.0);
    out.push_back({phases[i].t0, dirA * a, dirG * w});
    rec.shockTimes.push_back(phases[i].t0);
  }
  return out;
}

/// Lost samples: runs of 1-5 at random places, never the first or last sample
/// or a spiked one, always separated by a kept sample. Marks `removed`.
void planLost(std::size_t n, const SimConfig& c, const std::vector<char>& spiked,
              std::vector<char>& removed, FaultRecord& rec) {
  if (c.faults.lostSamples <= 0 || n < 3) return;
  Rng rng(c.seed, kLostStream);
  int left = c.faults.lostSamples;
  for (int attempt = 0; left > 0 && attempt < 100 * c.faults.lostSamples + 1000; ++attempt) {
    const int len = std::min(left, 1 + static_cast<int>(rng.below(5)));
    const std::size_t start = 1 + static_cast<std::size_t>(rng.below(n - 2));
    const std::size_t end = start + static_cast<std::size_t>(len);  // one past
    if (end > n - 1 || removed[start - 1] || removed[end]) continue;
    bool ok = true;
    for (std::size_t k = start; k < end && ok; ++k) ok = !removed[k] && !spiked[k];
    if (!ok) continue;
    std::fill(removed.begin() + static_cast<std::ptrdiff_t>(start),
              removed.begin() + static_cast<std::ptrdiff_t>(end), 1);
    rec.lostRuns.push_back({start, len});
    left -= len;
  }
  std::sort(rec.lostRuns.begin(), rec.lostRuns.end(),
            [](const auto& a, const auto& b) { return a.firstSeq < b.firstSeq; });
  rec.lostSamples = c.faults.lostSamples - left;
}

/// Route name for the metadata: the named route, or for given waypoints the
/// name the caller put in `route` (e.g. the checkpoint file's), else "custom".
std::string routeLabel(const SimConfig& c) {
  if (c.waypoints.empty()) return c.route;
  const std::vector<std::string> names = routeNames();
  const bool named = std::find(names.begin(), names.end(), c.route) != names.end();
  return (c.route.empty() || named) ? "custom" : c.route;
}

Metadata metadata(const SimConfig& c) {
  Metadata m;
  m.emplace_back("rate_hz", number(c.rateHz));
  m.emplace_back("device", std::string("model=footnav-sim;fw=") + FOOTNAV_VERSION);
  m.emplace_back("route", routeLabel(c));
  if (c.laps > 1) m.emplace_back("laps", std::to_string(c.laps));
  m.emplace_back("seed", std::to_string(c.seed));
  m.emplace_back("noise", c.noise.name());
  m.emplace_back("gait", c.gait.running ? "walk+run" : "walk");
  for (const std::string& name : GaitConfig::presetNames()) {
    GaitConfig g = GaitConfig::preset(name);
    g.running = c.gait.running;
    if (name != "paper" && c.gait == g) m.emplace_back("gait_preset", name);
  }
  if (c.faults.any()) m.emplace_back("faults", c.faults.toString());
  return m;
}

/// Which samples get spiked or lost, decided before sampling.
struct SamplePlan {
  std::size_t n = 0;
  std::vector<Spike> spikes;
  std::vector<char> removed;  ///< SampleFate per sample
  std::vector<Jump> jumps;
  std::vector<MagEvent> magEvents;
  std::vector<Shock> shocks;
};

/// The sensor side of one sample: ideal readings plus errors, spikes,
/// quantization and saturation (algorithms.md 1.1 conventions).
class SensorChain {
 public:
  SensorChain(const SimConfig& c)
      : m_cfg(c),
        m_noiseRng(c.seed, kNoiseStream),
        m_magRng(c.seed, kMagNoiseStream),
        m_calibRng(c.seed, kCalibStream),
        m_errors(c.noise, c.rateHz, m_noiseRng, m_calibRng) {
    const double dip = c.magneticDipDeg * kDegToRad;
    m_earth = c.magneticFieldUt * Vec3(0.0, std::cos(dip), -std::sin(dip));
    const NoiseModel& nm = c.noise;
    m_accRange = nm.enabled ? nm.accRange : 0.0;
    m_gyrRange = nm.enabled ? nm.gyrRange : 0.0;
    if (c.faults.clipAccG > 0.0) {
      const double clip = c.faults.clipAccG * kStandardGravity;
      m_accRange = m_accRange > 0.0 ? std::min(m_accRange, clip) : clip;
    }
    if (c.faults.clipGyrDps > 0.0) {
      const double clip = c.faults.clipGyrDps * kDegToRad;
      m_gyrRange = m_gyrRange > 0.0 ? std::min(m_gyrRange, clip) : clip;
    }
    // The sensor's anti-alias filter (a cut-off of 0.4 x the output
    // rate) passes a ringing above it attenuated,
    // and nothing above 0.3 x the rate (it would alias, here onto a net
    // velocity change).
    const double cutoff = 0.4 * c.rateHz;
    const double f = c.gait.shockHz;
    m_shockGain = 1.0 / std::sqrt(1.0 + (f / cutoff) * (f / cutoff));
    m_omega = 2.0 * kPi * std::min(f, 0.3 * c.rateHz);
    m_tau = c.gait.shockDecayMs * 1e-3;
  }

  /// Every sample passes here, lost ones too, so losses do not shift the noise.
  void read(const Kinematics& kin, double t, const SamplePlan& plan, std::size_t k, ImuSample& s) {
    s.acc = specificForce(kin);
    s.gyr = kin.w;
    if (!plan.shocks.empty()) addShock(t, plan.shocks, s);
    m_errors.addErrors(s.acc, s.gyr, m_noiseRng);
    while (m_spike < plan.spikes.size() && plan.spikes[m_spike].k == k) {
      s.acc += plan.spikes[m_spike].acc;
      s.gyr += plan.spikes[m_spike].gyr;
      ++m_spike;
    }
    const NoiseModel& nm = m_cfg.noise;
    if (nm.enabled || m_accRange > 0.0 || m_gyrRange > 0.0) {
      s.acc = quantizeAndSaturate(s.acc, nm.enabled ? nm.accQuantum : 0.0, m_accRange);
      s.gyr = quantizeAndSaturate(s.gyr, nm.enabled ? nm.gyrQuantum : 0.0, m_gyrRange);
    }
    if (m_cfg.magnetometer) s.mag = magnetometer(kin.q, t, plan.magEvents);
  }

 private:
  /// The latest heel strike's ringing: x(u) = e^(-u/tau) (1 - cos(w u)) / 2
  /// is the sensor's extra displacement (zero, with zero velocity, at the
  /// strike and again once it has died out); the accelerometer reads
  /// x'' / x''(0), the gyro x' / max x', times the shock's amplitudes.
  void addShock(double t, const std::vector<Shock>& shocks, ImuSample& s) {
    while (m_shock + 1 < shocks.size() && shocks[m_shock + 1].t <= t) ++m_shock;
    const Shock& sh = shocks[m_shock];
    const double u = t - sh.t;
    if (u < 0.0 || u > 12.0 * m_tau) return;
    const double e = std::exp(-u / m_tau);
    const double c = std::cos(m_omega * u);
    const double sn = std::sin(m_omega * u);
    const double wt = m_omega * m_tau;
    s.acc += sh.acc * (m_shockGain * e * (c - 2.0 * sn / wt + (1.0 - c) / (wt * wt)));
    s.gyr += sh.gyr * (m_shockGain * e * (sn - (1.0 - c) / wt));
  }

  Vec3 magnetometer(const Quat& q, double t, const std::vector<MagEvent>& events) {
    Vec3 field = m_earth;
    while (m_magEvent < events.size() && events[m_magEvent].t1 < t) ++m_magEvent;
    if (m_magEvent < events.size())
      field += magWeight(events[m_magEvent], t) * events[m_magEvent].field;
    Vec3 m = q.conjugate() * field;
    const NoiseModel& nm = m_cfg.noise;
    if (!nm.enabled) return m;
    if (nm.magNoise > 0.0)
      m += Vec3(m_magRng.normal(), m_magRng.normal(), m_magRng.normal()) * nm.magNoise;
    return quantizeAndSaturate(m, 0.0, nm.magRange);
  }

  const SimConfig& m_cfg;
  Rng m_noiseRng;
  Rng m_magRng;
  Rng m_calibRng;
  ImuErrorModel m_errors;
  Vec3 m_earth = Vec3::Zero();
  double m_accRange = 0.0;  ///< m/s^2, 0 = none (the range, or the clip fault's)
  double m_gyrRange = 0.0;
  double m_omega = 0.0;      ///< shock ringing, rad/s
  double m_tau = 0.0;        ///< shock decay, s
  double m_shockGain = 1.0;  ///< the anti-alias filter's gain at the ringing
  std::size_t m_spike = 0;
  std::size_t m_shock = 0;
  std::size_t m_magEvent = 0;
};

/// Samples the walk at cfg.rateHz into res (log, truth, states), skipping lost samples.
void sampleWalk(const Trajectory& traj, const SimConfig& c, const SamplePlan& plan,
                SimResult& res) {
  const std::size_t kept = plan.n - static_cast<std::size_t>(res.faults.lostSamples);
  res.log.samples.reserve(kept);
  res.truth.reserve(kept);
  if (c.fullTruth) res.states.reserve(kept);
  SensorChain sensors(c);
  Rng jitterRng(c.seed, kJitterStream);
  const double jitterStd = c.faults.jitterUs * 1e-6;
  const double jitterMax = 0.45 / c.rateHz;  // keeps t increasing
  std::size_t hint = 0;
  std::size_t jump = 0;
  double shift = 0.0;  ///< the log's clock minus the true time (after a Jump gap)
  ImuSample s;
  s.hasSeq = true;
  for (std::size_t k = 0; k < plan.n; ++k) {
    const double t = static_cast<double>(k) / c.rateHz;
    while (jump < plan.jumps.size() && plan.jumps[jump].k <= k) shift += plan.jumps[jump++].seconds;
    const Kinematics kin = traj.at(t, hint);
    sensors.read(kin, t, plan, k, s);
    const char fate = plan.removed[k];
    if (fate == kLost) continue;
    const double tLog = t + shift;
    if (fate != kGapDrop) {
      s.seq = k;
      s.t = tLog;
      if (jitterStd > 0.0) s.t += std::clamp(jitterRng.normal() * jitterStd, -jitterMax, jitterMax);
      ImuSample& row = res.log.samples.emplace_back(s);
      if (fate == kGapNan) {
        constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
        row.acc.setConstant(kNaN);
        row.gyr.setConstant(kNaN);
        if (row.hasMag()) row.mag.setConstant(kNaN);
      }
    }
    res.truth.push_back({tLog, kin.p, wrapPi(kin.footYaw) * kRadToDeg});
    if (c.fullTruth) {
      res.states.push_back({tLog, kin.p, kin.v, kin.a, kin.q, kin.w, specificForce(kin)});
    }
  }
}

}  // namespace

NoiseModel NoiseModel::paper() { return NoiseModel{}; }

// Datasheet sources and the reasoning for each figure: docs/simulator.md "IMU grades".
NoiseModel NoiseModel::consumer() {
  NoiseModel n;
  n.accNoiseDensity = 200e-6 * kStandardGravity;  // 200 ug/sqrt(Hz) (BMI160 180, ICM-20948 230)
  n.gyrNoiseDensity = 0.015 * kDegToRad;          // 0.015 deg/s/sqrt(Hz) (ICM-20948; BMI160 0.007)
  n.accBiasInstability = 0.1e-3 * kStandardGravity;  // 0.1 mg
  n.gyrBiasInstability = 10.0 / 3600.0 * kDegToRad;  // 10 deg/h
  n.biasCorrelationTime = 100.0;
  n.accRandomWalk = 3e-4;                     // m/s^2/sqrt(s): ~2 mg over an hour of warming
  n.gyrRandomWalk = 1e-4;                     // rad/s/sqrt(s): a warming part (issue 12)
  n.accTurnOnBias = 0.01 * kStandardGravity;  // 10 mg (datasheet zero-g offset +-40-60 mg max)
  n.gyrTurnOnBias = 0.3 * kDegToRad;          // 0.3 deg/s (zero-rate offset +-1-5 deg/s max)
  n.accRange = 16.0 * kStandardGravity;
  n.gyrRange = 2000.0 * kDegToRad;
  n.accQuantum = n.accRange * 2.0 / 65536.0;  // 16 bits over the range
  n.gyrQuantum = n.gyrRange * 2.0 / 65536.0;
  n.magNoise = 0.5;  // uT (AK09916: 0.15 uT LSB, ~0.5 uT noise)
  n.magRange = 4900.0;
  n.accScaleFactor = 0.005;  // sensitivity tolerance +-1-3 % max, trimmed: 0.5 % std
  n.gyrScaleFactor = 0.005;
  n.accMisalignment = 0.005;  // cross-axis sensitivity +-1-2 %: 5 mrad std
  n.gyrMisalignment = 0.005;
  n.gyrGSensitivity = 0.1 * kDegToRad / kStandardGravity;  // 0.1 deg/s/g
  return n;
}

NoiseModel NoiseModel::industrial() {
  NoiseModel n;
  n.accNoiseDensity = 0.037 / 60.0;                 // VRW 0.037 m/s/sqrt(h) (ADIS16470)
  n.gyrNoiseDensity = 0.34 / 60.0 * kDegToRad;      // ARW 0.34 deg/sqrt(h)
  n.accBiasInstability = 13e-6 * kStandardGravity;  // 13 ug
  n.gyrBiasInstability = 8.0 / 3600.0 * kDegToRad;  // 8 deg/h
  n.biasCorrelationTime = 100.0;
  n.accRandomWalk = 3e-5;
  n.gyrRandomWalk = 1e-5;
  n.accTurnOnBias = 2e-3 * kStandardGravity;  // 2 mg after factory calibration
  n.gyrTurnOnBias = 0.05 * kDegToRad;         // 0.05 deg/s
  n.accRange = 40.0 * kStandardGravity;
  n.gyrRange = 2000.0 * kDegToRad;
  n.accQuantum = 0.0;  // 32-bit outputs: no visible quantization
  n.gyrQuantum = 0.0;
  n.magNoise = 0.2;
  n.accScaleFactor = 0.001;  // +-0.1-0.3 % after factory calibration
  n.gyrScaleFactor = 0.001;
  n.accMisalignment = 0.035 * kDegToRad;  // +-0.035-0.05 deg
  n.gyrMisalignment = 0.05 * kDegToRad;
  n.gyrGSensitivity = 0.01 * kDegToRad / kStandardGravity;  // linear-g 0.01 deg/s/g
  return n;
}

std::vector<std::string> NoiseModel::presetNames() {
  return {"paper", "ideal", "consumer", "industrial"};
}

NoiseModel NoiseModel::preset(const std::string& name) {
  if (name == "paper") return paper();
  if (name == "ideal") return ideal();
  if (name == "consumer") return consumer();
  if (name == "industrial") return industrial();
  throw std::invalid_argument("unknown noise model \"" + name +
                              "\" (known: " + joinNames(presetNames()) + ")");
}

std::string NoiseModel::name() const {
  if (*this == paper()) return "paper";
  if (*this == ideal() || !enabled) return "ideal";
  if (*this == consumer()) return "consumer";
  if (*this == industrial()) return "industrial";
  return "custom";
}

NoiseModel NoiseModel::ideal() {
  NoiseModel n;
  n.accNoiseDensity = n.gyrNoiseDensity = 0.0;
  n.accBiasInstability = n.gyrBiasInstability = 0.0;
  n.accRandomWalk = n.gyrRandomWalk = 0.0;
  n.accTurnOnBias = n.gyrTurnOnBias = 0.0;
  n.accQuantum = n.gyrQuantum = 0.0;
  n.accRange = n.gyrRange = n.magRange = 0.0;
  n.magNoise = 0.0;
  n.enabled = false;
  return n;
}

SimResult simulate(const SimConfig& cfg) {
  validate(cfg);
  SimResult res;
  res.route = routeOf(cfg);
  std::vector<Phase> phases =
      planPhases(planFootfalls(res.route, cfg.gait), cfg.gait, cfg.stillSeconds);
  applySlips(phases, cfg.faults, cfg.seed, res.faults);
  applySkids(phases, cfg.faults, cfg.seed, res.faults);
  addStanceMotion(phases, cfg.gait, cfg.seed, kWobbleStream);
  // The final still period ends on a sample instant, so the last sample is the walk's end.
  phases.back().t1 = std::ceil(phases.back().t1 * cfg.rateHz - 1e-6) / cfg.rateHz;
  for (const Phase& ph : phases) {
    if (ph.kind == Phase::Kind::Stance && ph.t1 > ph.t0) {
      res.contactIntervals.emplace_back(ph.t0, ph.t1);
      res.stanceIntervals.emplace_back(ph.t0 + ph.loadSeconds, ph.t1 - ph.riseSeconds);
    }
  }
  const Quat mount = Quat(Eigen::AngleAxisd(cfg.gait.mountPitchDeg * kDegToRad, Vec3::UnitY())) *
                     Quat(Eigen::AngleAxisd(cfg.gait.mountRollDeg * kDegToRad, Vec3::UnitX()));
  const Trajectory traj(std::move(phases), mount);

  SamplePlan plan;
  plan.n = static_cast<std::size_t>(std::floor(traj.duration() * cfg.rateHz + 1e-9)) + 1;
  require(plan.n <= kMaxSamples, "the walk would have " + std::to_string(plan.n) +
                                     " samples (limit " + std::to_string(kMaxSamples) + ")");
  std::vector<char> spiked(plan.n, 0);
  plan.spikes = planSpikes(plan.n, traj.phases(), cfg, spiked);
  for (const Spike& sp : plan.spikes) {
    res.faults.spikeTimes.push_back(static_cast<double>(sp.k) / cfg.rateHz);
  }
  plan.removed.assign(plan.n, kKeep);
  planGaps(plan.n, traj.phases(), cfg, plan.removed, plan.jumps, res.faults);
  planLost(plan.n, cfg, spiked, plan.removed, res.faults);
  plan.magEvents = planMagEvents(cfg, traj.duration(), res.faults);
  plan.shocks = planShocks(traj.phases(), cfg, res.faults);

  sampleWalk(traj, cfg, plan, res);
  res.log.meta = metadata(cfg);
  res.log.rateHz = cfg.rateHz;
  res.log.format = io::LogFormat::FootnavV1;
  res.log.hasMag = cfg.magnetometer;
  return res;
}

}  // namespace footnav::sim
