#include "nav/sim/gait_plan.hpp"

#include <algorithm>
#include <cmath>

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
  double stance = 0.0;
  double swing = 0.0;
};

StrideTiming timing(const GaitConfig& g, bool running) {
  const double cycle = running ? g.runStrideTime : g.strideTime;
  const double frac = running ? g.runStanceFraction : g.stanceFraction;
  return {cycle * frac, cycle * (1.0 - frac)};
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
  return plan;
}

std::vector<Phase> planPhases(const FootfallPlan& plan, const GaitConfig& g, double stillSeconds) {
  const auto& f = plan.footfalls;
  std::vector<Phase> phases;
  double t = 0.0;
  double yaw = f[0].yawOut;  // unwrapped, continuous
  phases.push_back(stance(t, stillSeconds, f[0].pos, yaw));
  t += stillSeconds;
  for (std::size_t j = 0; j + 1 < f.size(); ++j) {
    const bool run = plan.runningStride[j];
    const StrideTiming tm = timing(g, run);
    if (j > 0) {
      phases.push_back(stance(t, tm.stance, f[j].pos, yaw));
      t += tm.stance;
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
  return phases;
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
