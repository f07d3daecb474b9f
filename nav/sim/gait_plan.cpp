#include "nav/sim/gait_plan.hpp"

#include "nav/sim/random.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace footnav::sim {
namespace {

/// Part of one route segment walked with one gait.
struct Piece {
  double s0 = 0.0;  ///< arc length along the segment, m
  double s1 = 0.0;
  bool running = false;
};

double strideOf(const GaitConfig& g, bool running) {
  return running ? g.runStrideLength : g.strideLength;
}

/// Cuts a segment [0, len] (route arc [a0, a0 + len]) at the running-zone
/// bounds; pieces shorter than half their stride merge into a neighbour.
std::vector<Piece> cutSegment(double a0, double len, const GaitConfig& g, double total) {
  std::vector<double> cuts{0.0};
  if (g.running) {
    for (double b : {total / 3.0, 2.0 * total / 3.0}) {
      if (b > a0 && b < a0 + len) cuts.push_back(b - a0);
    }
  }
  cuts.push_back(len);
  std::vector<Piece> pieces;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double mid = a0 + 0.5 * (cuts[i] + cuts[i + 1]);
    const bool run = g.running && mid > total / 3.0 && mid < 2.0 * total / 3.0;
    pieces.push_back({cuts[i], cuts[i + 1], run});
  }
  for (bool merged = true; merged && pieces.size() > 1;) {
    merged = false;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const Piece& p = pieces[i];
      if (p.s1 - p.s0 >= 0.5 * strideOf(g, p.running)) continue;
      const std::size_t into = (i + 1 < pieces.size()) ? i + 1 : i - 1;
      pieces[into].s0 = std::min(pieces[into].s0, p.s0);
      pieces[into].s1 = std::max(pieces[into].s1, p.s1);
      pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(i));
      merged = true;
      break;
    }
  }
  return pieces;
}

Vec3 point(const Checkpoint& c) { return Vec3(c.x, c.y, 0.0); }

/// Sets the stance yaws: straight on along a segment; at a corner half of the
/// turn is made in the arriving swing and half in the leaving one, or the
/// whole turn in place when the gait asks for it.
void setYaws(FootfallPlan& plan, const GaitConfig& g) {
  auto& f = plan.footfalls;
  const std::size_t n = f.size();
  std::vector<double> heading(n - 1);
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const Vec3 d = f[j + 1].pos - f[j].pos;
    heading[j] = std::atan2(d.y(), d.x());
  }
  f[0].yawIn = f[0].yawOut = heading[0];
  f[n - 1].yawIn = f[n - 1].yawOut = heading[n - 2];
  for (std::size_t j = 1; j + 1 < n; ++j) {
    const double turn = wrapPi(heading[j] - heading[j - 1]);
    if (std::abs(turn) < 1e-9) {
      f[j].yawIn = f[j].yawOut = heading[j];
    } else if (g.turnInPlaceSeconds > 0.0) {
      f[j].yawIn = heading[j - 1];
      f[j].yawOut = heading[j];
      f[j].pivot = true;
    } else {
      f[j].yawIn = f[j].yawOut = wrapPi(heading[j - 1] + 0.5 * turn);
    }
  }
}

struct StrideTiming {
  double stance = 0.0;  ///< ground contact, heel strike to toe-off
  double swing = 0.0;
  double load = 0.0;  ///< heel strike to foot flat
  double rise = 0.0;  ///< heel rise to toe-off
};

StrideTiming timing(const GaitConfig& g, bool running) {
  const double cycle = running ? g.runStrideTime : g.strideTime;
  const double frac = running ? g.runStanceFraction : g.stanceFraction;
  const double stance = cycle * frac;
  return {stance, cycle * (1.0 - frac),
          stance * (running ? g.runLoadingFraction : g.loadingFraction),
          stance * (running ? g.runHeelRiseFraction : g.heelRiseFraction)};
}

Phase stance(double t0, double dur, const Vec3& p, double yaw) {
  Phase ph;
  ph.kind = Phase::Kind::Stance;
  ph.t0 = t0;
  ph.t1 = t0 + dur;
  ph.p0 = p;
  ph.plannedEnd = p;
  ph.yaw0 = yaw;
  return ph;
}

/// Heel-to-toe roll of a stance: loading after a heel strike (`load` s),
/// heel rise before a toe-off (`rise` s).
void setRoll(Phase& ph, const GaitConfig& g, double load, double rise) {
  ph.heelLever = Vec3(g.heelLeverM, 0.0, g.imuHeightM);
  ph.toeLever = Vec3(-g.toeLeverM, 0.0, g.imuHeightM);
  if (load > 0.0) {
    ph.loadSeconds = load;
    ph.pitchIn = -g.strikePitchDeg * kDegToRad;
  }
  if (rise > 0.0) {
    ph.riseSeconds = rise;
    ph.pitchOut = g.toeOffPitchDeg * kDegToRad;
  }
}

/// Each swing starts at its stance's toe-off attitude and position offset and
/// ends at the next stance's heel-strike ones.
void linkRoll(std::vector<Phase>& phases) {
  for (std::size_t i = 1; i + 1 < phases.size(); ++i) {
    Phase& sw = phases[i];
    if (sw.kind != Phase::Kind::Swing) continue;
    const Phase& prev = phases[i - 1];
    const Phase& next = phases[i + 1];
    Vec3 v;
    Vec3 a;
    if (prev.kind == Phase::Kind::Stance && prev.riseSeconds > 0.0) {
      sw.pitch0 = prev.pitchOut;
      rollOffset(prev.yaw0, prev.pitchOut, 0.0, 0.0, prev.toeLever, sw.off0, v, a);
    }
    if (next.kind == Phase::Kind::Stance && next.loadSeconds > 0.0) {
      sw.pitch1 = next.pitchIn;
      rollOffset(next.yaw0, next.pitchIn, 0.0, 0.0,
                 next.pitchIn <= 0.0 ? next.heelLever : next.toeLever, sw.off1, v, a);
    }
  }
}

}  // namespace

double wrapPi(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

FootfallPlan planFootfalls(const std::vector<Checkpoint>& route, const GaitConfig& g) {
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    total += (point(route[i + 1]) - point(route[i])).norm();
  }
  FootfallPlan plan;
  plan.footfalls.push_back({point(route[0]), 0.0, 0.0, false});
  double a0 = 0.0;
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    const Vec3 from = point(route[i]);
    const Vec3 d = point(route[i + 1]) - from;
    const double len = d.norm();
    for (const Piece& p : cutSegment(a0, len, g, total)) {
      const double pieceLen = p.s1 - p.s0;
      const int n = std::max(1, static_cast<int>(std::lround(pieceLen / strideOf(g, p.running))));
      for (int k = 1; k <= n; ++k) {
        // The piece's last footfall is computed from its end so a waypoint is hit exactly.
        const double s = (k == n) ? p.s1 : p.s0 + pieceLen * k / n;
        const Vec3 pos = (s == len) ? point(route[i + 1]) : Vec3(from + d * (s / len));
        plan.footfalls.push_back({pos, 0.0, 0.0, false});
        plan.runningStride.push_back(p.running);
      }
    }
    a0 += len;
  }
  setYaws(plan, g);
  for (std::size_t j = 0; j < plan.footfalls.size(); ++j) {
    plan.footfalls[j].pos.z() = static_cast<double>(j) * g.climbPerStride;
  }
  return plan;
}

std::vector<Phase> planPhases(const FootfallPlan& plan, const GaitConfig& g, double stillSeconds) {
  const auto& f = plan.footfalls;
  std::vector<Phase> phases;
  double t = 0.0;
  double yaw = f[0].yawOut;  // unwrapped, continuous
  phases.push_back(stance(t, stillSeconds, f[0].pos, yaw));
  t += stillSeconds;
  const StrideTiming first = timing(g, plan.runningStride.front());
  setRoll(phases.back(), g, 0.0, std::min(first.rise, 0.5 * stillSeconds));
  for (std::size_t j = 0; j + 1 < f.size(); ++j) {
    const bool run = plan.runningStride[j];
    const StrideTiming tm = timing(g, run);
    if (j > 0) {
      phases.push_back(stance(t, tm.stance, f[j].pos, yaw));
      t += tm.stance;
      setRoll(phases.back(), g, tm.load, f[j].pivot ? 0.0 : tm.rise);
      if (f[j].pivot) {
        Phase pv;
        pv.kind = Phase::Kind::Swing;
        pv.t0 = t;
        pv.t1 = t + g.turnInPlaceSeconds;
        pv.p0 = pv.plannedEnd = f[j].pos;
        pv.yaw0 = yaw;
        pv.dyaw = wrapPi(f[j].yawOut - f[j].yawIn);
        pv.lift = 0.03;
        phases.push_back(pv);
        t = pv.t1;
        yaw += pv.dyaw;
        phases.push_back(stance(t, tm.stance, f[j].pos, yaw));
        t += tm.stance;
        setRoll(phases.back(), g, 0.0, tm.rise);
      }
    }
    Phase sw;
    sw.kind = Phase::Kind::Swing;
    sw.t0 = t;
    sw.t1 = t + tm.swing;
    sw.p0 = f[j].pos;
    sw.dp = f[j + 1].pos - f[j].pos;
    sw.plannedEnd = f[j + 1].pos;
    sw.yaw0 = yaw;
    sw.dyaw = wrapPi(f[j + 1].yawIn - f[j].yawOut);
    sw.lift = g.swingHeight;
    sw.pitchAmp = g.heelOffPitchDeg * kDegToRad;
    sw.rollAmp = g.swingRollDeg * kDegToRad;
    phases.push_back(sw);
    t = sw.t1;
    yaw += sw.dyaw;
  }
  phases.push_back(stance(t, stillSeconds, f.back().pos, yaw));
  const StrideTiming last = timing(g, plan.runningStride.back());
  setRoll(phases.back(), g, std::min(last.load, 0.5 * stillSeconds), 0.0);
  linkRoll(phases);
  return phases;
}

void addStanceMotion(std::vector<Phase>& phases, const GaitConfig& g, std::uint64_t seed,
                     std::uint64_t stream) {
  if (g.stanceJitterMm <= 0.0 && g.stanceJitterDeg <= 0.0) return;
  Rng rng(seed, stream);
  // Two sines of relative amplitudes 1 and 0.5: rms 0.79 of the first's amplitude.
  constexpr double kRmsOfTwoSines = 0.7906;
  for (Phase& ph : phases) {
    if (ph.kind != Phase::Kind::Stance) continue;
    ph.wobbles = true;
    for (std::size_t i = 0; i < 6; ++i) {
      const double rms = i < 3 ? g.stanceJitterMm * 1e-3 : g.stanceJitterDeg * kDegToRad;
      ph.wobble.amp[i] = rms / kRmsOfTwoSines * rng.uniform(0.5, 1.5);
      ph.wobble.w1[i] = 2.0 * kPi * rng.uniform(2.0, 12.0);
      ph.wobble.w2[i] = 2.0 * kPi * rng.uniform(2.0, 12.0);
      ph.wobble.ph1[i] = rng.uniform(-kPi, kPi);
      ph.wobble.ph2[i] = rng.uniform(-kPi, kPi);
    }
  }
}

void chainPositions(std::vector<Phase>& phases) {
  for (std::size_t i = 1; i < phases.size(); ++i) {
    const Phase& prev = phases[i - 1];
    Phase& ph = phases[i];
    ph.p0 = prev.p0 + prev.dp;
    if (ph.kind == Phase::Kind::Swing) ph.dp = ph.plannedEnd - ph.p0;
  }
}

}  // namespace footnav::sim

namespace footnav::sim {

GaitConfig GaitConfig::forSpeed(double speed) {
  if (!(std::isfinite(speed) && speed >= 0.3 && speed <= 2.5)) {
    throw std::invalid_argument("gait: walking speed must be between 0.3 and 2.5 m/s");
  }
  const double v = speed;
  GaitConfig g;
  g.strideTime = 0.72 + 0.37 / v;
  g.strideLength = v * g.strideTime;
  g.stanceFraction = 0.70 - 0.06 * v;
  g.loadingFraction = 0.13;
  g.heelRiseFraction = std::clamp(0.30 + 0.10 * v, 0.3, 0.5);
  g.strikePitchDeg = 12.0 + 8.0 * v;
  g.toeOffPitchDeg = 35.0 + 12.0 * v;
  g.heelOffPitchDeg = 10.0 + 5.0 * v;
  g.swingHeight = 0.10 + 0.04 * v;
  g.stanceJitterMm = 0.05;
  g.stanceJitterDeg = 0.15;
  g.shockG = std::min(10.0, 3.0 + 5.0 * v);
  g.shockHz = 60.0;
  g.shockDecayMs = 20.0;
  g.shockRateDps = 30.0 + 40.0 * v;
  g.runStrideLength = 2.1;
  g.runStrideTime = 0.7;
  g.runStanceFraction = 0.33;
  g.runLoadingFraction = 0.2;
  g.runHeelRiseFraction = 0.5;
  return g;
}

std::vector<std::string> GaitConfig::presetNames() {
  return {"paper", "slow", "normal", "fast", "run", "stairs-up", "stairs-down"};
}

GaitConfig GaitConfig::preset(const std::string& name) {
  if (name == "paper") return GaitConfig{};
  if (name == "slow") return forSpeed(0.6);
  if (name == "normal") return forSpeed(1.3);
  if (name == "fast") return forSpeed(1.9);
  if (name == "run") {
    GaitConfig g = forSpeed(1.3);
    g.running = true;
    g.shockG = 10.0;
    return g;
  }
  if (name == "stairs-up" || name == "stairs-down") {
    const bool up = name == "stairs-up";
    GaitConfig g = forSpeed(0.5);
    g.strideLength = 0.6;  // two treads of 0.30 m
    g.strideTime = up ? 1.05 : 1.0;
    g.heelRiseFraction = 0.35;
    g.climbPerStride = up ? 0.34 : -0.34;  // two risers of 0.17 m
    g.swingHeight = 0.08;
    g.loadingFraction = up ? 0.05 : 0.10;  // forefoot first going down, flat going up
    g.strikePitchDeg = up ? 5.0 : -10.0;   // stepping down lands toe first
    g.shockG = up ? 2.0 : 5.0;
    return g;
  }
  throw std::invalid_argument("unknown gait \"" + name +
                              "\" (known gaits: " + joinNames(presetNames()) + ")");
}

}  // namespace footnav::sim
