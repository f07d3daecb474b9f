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
  for (double deg : {g.heelOffPitchDeg, g.swingRollDeg, g.mountRollDeg, g.mountPitchDeg}) {
    require(std::isfinite(deg) && std::abs(deg) < 80.0, "gait angles must be within +-80 deg");
  }
}

void validateNoise(const NoiseModel& n) {
  for (double x :
       {n.accNoiseDensity, n.gyrNoiseDensity, n.accBiasInstability, n.gyrBiasInstability,
        n.biasCorrelationTime, n.accRandomWalk, n.gyrRandomWalk, n.accTurnOnBias, n.gyrTurnOnBias,
        n.accQuantum, n.gyrQuantum, n.accRange, n.gyrRange, n.magRange, n.magNoise}) {
    require(finiteNonNeg(x), "noise model terms must be finite and >= 0");
  }
}

void validateFaults(const FaultConfig& f) {
  require(
      f.spikes >= 0 && f.slips >= 0 && f.skids >= 0 && f.lostSamples >= 0 && f.magDisturbances >= 0,
      "fault counts must be >= 0");
  for (double x :
       {f.spikeAcc, f.spikeGyr, f.slipSpeed, f.skidDistance, f.jitterUs, f.magDisturbanceUt}) {
    require(finiteNonNeg(x), "fault amplitudes must be finite and >= 0");
  }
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

std::string noiseName(const NoiseModel& n) {
  if (n == NoiseModel::paper()) return "paper";
  if (n == NoiseModel::ideal() || !n.enabled) return "ideal";
  return "custom";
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
    const double d = dMax * rng.uniform(0.7, 1.0);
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

/// Spikes: single-sample accel and gyro errors at random samples inside inner stances.
std::vector<Spike> planSpikes(std::size_t n, const std::vector<Phase>& phases, const SimConfig& c,
                              std::vector<char>& spiked) {
  std::vector<Spike> out;
  if (c.faults.spikes <= 0) return out;
  std::vector<std::size_t> stances = innerStances(phases);
  if (stances.empty()) stances = {0};
  std::vector<std::size_t> candidates;
  for (std::size_t i : stances) {
    const auto k0 = static_cast<std::size_t>(std::floor(phases[i].t0 * c.rateHz)) + 1;
    const auto k1 = static_cast<std::size_t>(std::ceil(phases[i].t1 * c.rateHz));
    for (std::size_t k = k0; k < k1 && k < n; ++k) candidates.push_back(k);
  }
  Rng rng(c.seed, kSpikeStream);
  for (std::size_t k : pick(candidates, static_cast<std::size_t>(c.faults.spikes), rng)) {
    const Vec3 acc = rng.unitVector() * c.faults.spikeAcc;
    const Vec3 gyr = rng.unitVector() * c.faults.spikeGyr;
    out.push_back({k, acc, gyr});
    spiked[k] = 1;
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
  m.emplace_back("noise", noiseName(c.noise));
  m.emplace_back("gait", c.gait.running ? "walk+run" : "walk");
  if (c.faults.any()) m.emplace_back("faults", c.faults.toString());
  return m;
}

/// Which samples get spiked or lost, decided before sampling.
struct SamplePlan {
  std::size_t n = 0;
  std::vector<Spike> spikes;
  std::vector<char> removed;
  std::vector<MagEvent> magEvents;
};

/// The sensor side of one sample: ideal readings plus errors, spikes,
/// quantization and saturation (algorithms.md 1.1 conventions).
class SensorChain {
 public:
  SensorChain(const SimConfig& c)
      : m_cfg(c),
        m_noiseRng(c.seed, kNoiseStream),
        m_magRng(c.seed, kMagNoiseStream),
        m_errors(c.noise, c.rateHz, m_noiseRng) {
    const double dip = c.magneticDipDeg * kDegToRad;
    m_earth = c.magneticFieldUt * Vec3(0.0, std::cos(dip), -std::sin(dip));
  }

  /// Every sample passes here, lost ones too, so losses do not shift the noise.
  void read(const Kinematics& kin, double t, const SamplePlan& plan, std::size_t k, ImuSample& s) {
    s.acc = specificForce(kin);
    s.gyr = kin.w;
    m_errors.addErrors(s.acc, s.gyr, m_noiseRng);
    if (m_spike < plan.spikes.size() && plan.spikes[m_spike].k == k) {
      s.acc += plan.spikes[m_spike].acc;
      s.gyr += plan.spikes[m_spike].gyr;
      ++m_spike;
    }
    const NoiseModel& nm = m_cfg.noise;
    if (nm.enabled) {
      s.acc = quantizeAndSaturate(s.acc, nm.accQuantum, nm.accRange);
      s.gyr = quantizeAndSaturate(s.gyr, nm.gyrQuantum, nm.gyrRange);
    }
    if (m_cfg.magnetometer) s.mag = magnetometer(kin.q, t, plan.magEvents);
  }

 private:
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
  ImuErrorModel m_errors;
  Vec3 m_earth = Vec3::Zero();
  std::size_t m_spike = 0;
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
  ImuSample s;
  s.hasSeq = true;
  for (std::size_t k = 0; k < plan.n; ++k) {
    const double t = static_cast<double>(k) / c.rateHz;
    const Kinematics kin = traj.at(t, hint);
    sensors.read(kin, t, plan, k, s);
    if (plan.removed[k]) continue;
    s.seq = k;
    s.t = t;
    if (jitterStd > 0.0) s.t += std::clamp(jitterRng.normal() * jitterStd, -jitterMax, jitterMax);
    res.log.samples.push_back(s);
    res.truth.push_back({t, kin.p, wrapPi(kin.footYaw) * kRadToDeg});
    if (c.fullTruth) {
      res.states.push_back({t, kin.p, kin.v, kin.a, kin.q, kin.w, specificForce(kin)});
    }
  }
}

}  // namespace

NoiseModel NoiseModel::paper() { return NoiseModel{}; }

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
  // The final still period ends on a sample instant, so the last sample is the walk's end.
  phases.back().t1 = std::ceil(phases.back().t1 * cfg.rateHz - 1e-6) / cfg.rateHz;
  for (const Phase& ph : phases) {
    if (ph.kind == Phase::Kind::Stance && ph.t1 > ph.t0) {
      res.stanceIntervals.emplace_back(ph.t0, ph.t1);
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
  plan.removed.assign(plan.n, 0);
  planLost(plan.n, cfg, spiked, plan.removed, res.faults);
  plan.magEvents = planMagEvents(cfg, traj.duration(), res.faults);

  sampleWalk(traj, cfg, plan, res);
  res.log.meta = metadata(cfg);
  res.log.rateHz = cfg.rateHz;
  res.log.format = io::LogFormat::FootnavV1;
  res.log.hasMag = cfg.magnetometer;
  return res;
}

}  // namespace footnav::sim
