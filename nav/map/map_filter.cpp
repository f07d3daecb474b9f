#include "nav/map/map_filter.hpp"

#include "nav/attitude/rotation.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace footnav::map {
namespace {

constexpr std::uint64_t kStream = 0x6d6170;  // "map"

Vec2 rotated(const Vec2& v, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace

Vec2 MapFilter::sourceXY(const NavEpoch& e) const {
  const Vec3& p = e.est[static_cast<std::size_t>(m_cfg.source)].p;
  return {p.x(), p.y()};
}

double MapFilter::sourceYaw(const NavEpoch& e) const {
  return yawOf(e.est[static_cast<std::size_t>(m_cfg.source)].q);
}

MapFilter::MapFilter(std::shared_ptr<const WallGrid> walls, const MapConfig& cfg,
                     const MapStart& start)
    : m_walls(std::move(walls)), m_cfg(cfg), m_start(start), m_rng(cfg.seed, kStream) {
  if (m_cfg.particles < 1 || m_cfg.particles > 1'000'000) {
    throw std::invalid_argument("map filter: particles must be in 1..1000000, not " +
                                std::to_string(m_cfg.particles));
  }
  if (!m_walls) m_walls = std::make_shared<WallGrid>();
}

void MapFilter::initialise(const Vec2& p, double psi, double posSigma, double psiSigma, bool full) {
  const auto n = static_cast<std::size_t>(m_cfg.particles);
  m_particles.assign(n, Particle{});
  const double driftSigma = m_cfg.startDriftSigmaDegS * kDegToRad;
  const bool centreFree = !m_walls->wallAt(p);
  for (Particle& q : m_particles) {
    q.alive = false;
    // A particle starts in free space on the estimate's side of every wall.
    for (int attempt = 0; attempt < 20 && !q.alive; ++attempt) {
      const Vec2 c = p + posSigma * Vec2(m_rng.normal(), m_rng.normal());
      if (m_walls->wallAt(c) || (centreFree && m_walls->crosses(p, c))) continue;
      q.x = c.x();
      q.y = c.y();
      q.alive = true;
    }
    if (!q.alive && full) {  // nowhere free near the estimate: keep it alive there
      q.x = p.x();
      q.y = p.y();
      q.alive = true;
    }
    q.psi = psi + psiSigma * m_rng.normal();
    q.omega = driftSigma * m_rng.normal();
    q.scale = 1.0 + m_cfg.startScaleSigma * m_rng.normal();
  }
}

bool MapFilter::propagate(const Vec2& d, double dt, double dyaw, double gain) {
  const double psiSigma =
      gain * std::sqrt(std::pow(m_cfg.headingNoiseDegSqrtS * kDegToRad, 2) * dt +
                       std::pow(m_cfg.headingNoisePerTurn * std::abs(dyaw), 2));
  const double omegaSigma = gain * m_cfg.driftNoiseDegSPerSqrtS * kDegToRad * std::sqrt(dt);
  const double lenSigma = gain * m_cfg.lengthNoise;
  const double scaleSigma = gain * m_cfg.scaleNoise;
  const double posSigma = gain * m_cfg.positionNoiseM;
  bool any = false;
  for (Particle& q : m_particles) {
    if (!q.alive) continue;
    q.omega += omegaSigma * m_rng.normal();
    q.psi += q.omega * dt + psiSigma * m_rng.normal();
    q.scale += scaleSigma * m_rng.normal();
    const double len = q.scale * (1.0 + lenSigma * m_rng.normal());
    const Vec2 from(q.x, q.y);
    const Vec2 to =
        from + len * rotated(d, q.psi) + posSigma * Vec2(m_rng.normal(), m_rng.normal());
    if (m_walls->crosses(from, to)) {
      q.alive = false;
      continue;
    }
    q.x = to.x();
    q.y = to.y();
    any = true;
  }
  return any;
}

void MapFilter::resample() {
  m_index.clear();
  for (std::uint32_t i = 0; i < m_particles.size(); ++i) {
    if (m_particles[i].alive) m_index.push_back(i);
  }
  if (m_index.empty()) return;
  const std::size_t n = m_particles.size();
  const double m = static_cast<double>(m_index.size());
  const double u0 = m_rng.uniform();
  std::vector<Particle> next(n);
  std::vector<std::uint32_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto k = static_cast<std::size_t>((u0 + static_cast<double>(i)) * m / static_cast<double>(n));
    k = std::min(k, m_index.size() - 1);
    next[i] = m_particles[m_index[k]];
    parent[i] = m_parent[m_index[k]];
  }
  m_particles.swap(next);
  m_parent.swap(parent);
  ++m_stats.resamplings;
}

void MapFilter::stride(const Vec2& d, double dt, double dyaw) {
  ++m_stats.strides;
  const std::size_t n = m_particles.size();
  m_parent.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) m_parent[i] = i;
  m_before = m_particles;
  bool ok = propagate(d, dt, dyaw, 1.0);
  if (!ok) {
    m_particles = m_before;
    ok = propagate(d, dt, dyaw, m_cfg.recoveryNoiseFactor);
    if (ok) ++m_stats.recoveries;
  }
  m_lostAtLast = !ok;
  if (!ok) {
    // Lost: a wider cloud around where the estimate says the stride ended;
    // each new particle descends from one that was alive before the stride.
    ++m_stats.reinits;
    const Vec2 centre = m_mean + m_meanScale * rotated(d, m_meanPsi);
    initialise(centre, m_meanPsi, m_cfg.reinitPositionSigmaM,
               m_cfg.reinitHeadingSigmaDeg * kDegToRad, true);
    m_index.clear();
    for (std::uint32_t i = 0; i < n; ++i) {
      if (m_before[i].alive) m_index.push_back(i);
    }
    for (std::size_t i = 0; i < n && !m_index.empty(); ++i) {
      m_parent[i] = m_index[i % m_index.size()];
    }
    return;
  }
  std::size_t alive = 0;
  for (const Particle& q : m_particles) alive += q.alive ? 1 : 0;
  if (static_cast<double>(alive) < m_cfg.resampleBelow * static_cast<double>(n)) resample();
}

void MapFilter::updateEstimate() {
  Vec2 sum = Vec2::Zero();
  double s = 0.0;
  double c = 0.0;
  double scale = 0.0;
  std::size_t alive = 0;
  for (const Particle& q : m_particles) {
    if (!q.alive) continue;
    sum += Vec2(q.x, q.y);
    s += std::sin(q.psi);
    c += std::cos(q.psi);
    scale += q.scale;
    ++alive;
  }
  m_stats.alive = alive;
  if (alive == 0) return;
  const double inv = 1.0 / static_cast<double>(alive);
  m_mean = sum * inv;
  m_meanPsi = std::atan2(s, c);
  m_meanScale = scale * inv;
  double var = 0.0;
  for (const Particle& q : m_particles) {
    if (q.alive) var += (Vec2(q.x, q.y) - m_mean).squaredNorm();
  }
  m_stats.spread = std::sqrt(var * inv);
}

void MapFilter::record(std::size_t epoch) {
  if (!m_cfg.keepHistory) return;
  Generation g;
  g.epoch = epoch;
  const std::size_t n = m_particles.size();
  g.x.resize(n);
  g.y.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    g.x[i] = static_cast<float>(m_particles[i].x);
    g.y[i] = static_cast<float>(m_particles[i].y);
  }
  g.parent = m_parent;
  m_generations.push_back(std::move(g));
}

MapPoint MapFilter::pointAt(const NavEpoch& e) const {
  MapPoint m;
  m.t = e.t;
  m.p = m_mean + m_meanScale * rotated(sourceXY(e) - m_lastSource, m_meanPsi);
  m.z = e.est[static_cast<std::size_t>(m_cfg.source)].p.z();
  m.yaw = wrapPi(sourceYaw(e) + m_meanPsi);
  m.spread = m_stats.spread;
  return m;
}

void MapFilter::push(const NavEpoch& e, std::vector<MapPoint>& out) {
  if (!m_started) {
    m_started = true;
    const double psi0 = wrapPi(m_start.yawDeg * kDegToRad - sourceYaw(e));
    initialise(m_start.position, psi0, m_cfg.startPositionSigmaM,
               m_cfg.startHeadingSigmaDeg * kDegToRad, true);
    m_parent.resize(m_particles.size());
    for (std::uint32_t i = 0; i < m_parent.size(); ++i) m_parent[i] = i;
    m_lastSource = sourceXY(e);
    m_lastYaw = sourceYaw(e);
    m_lastT = e.t;
    updateEstimate();
    record(0);
  } else if (m_prevStance && !e.detector.stance) {
    // The previous epoch was the stance's last: a stride ended there.
    endStrideAtPrevious();
  }
  m_prevStance = e.detector.stance;
  m_prevEpoch = e;
  const MapPoint m = pointAt(e);
  if (m_cfg.keepHistory) {
    const Vec2 o = sourceXY(e);
    m_epochs.push_back({e.t, o.x(), o.y(), static_cast<float>(m.z),
                        static_cast<float>(sourceYaw(e)), static_cast<float>(m.spread)});
  }
  out.push_back(m);
}

void MapFilter::push(const std::vector<NavEpoch>& epochs, std::vector<MapPoint>& out) {
  for (const NavEpoch& e : epochs) push(e, out);
}

void MapFilter::finish() {
  if (!m_started || !m_prevStance) return;
  endStrideAtPrevious();
  m_prevStance = false;
}

void MapFilter::endStrideAtPrevious() {
  const Vec2 o = sourceXY(m_prevEpoch);
  const double yaw = sourceYaw(m_prevEpoch);
  stride(o - m_lastSource, std::max(0.0, m_prevEpoch.t - m_lastT), wrapPi(yaw - m_lastYaw));
  m_lastSource = o;
  m_lastYaw = yaw;
  m_lastT = m_prevEpoch.t;
  updateEstimate();
  record(m_epochs.size() - 1);
}

std::vector<MapPoint> MapFilter::smoothedTrack() const {
  std::vector<MapPoint> out;
  if (m_generations.empty() || m_epochs.empty()) return out;
  const std::size_t gens = m_generations.size();
  const std::size_t n = m_particles.size();
  std::vector<std::uint32_t> finals;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (m_particles[i].alive) finals.push_back(i);
  }
  if (finals.empty()) {
    for (std::uint32_t i = 0; i < n; ++i) finals.push_back(i);
  }
  // The mean of the final particles' ancestral lines, stride by stride.
  std::vector<Vec2> mean(gens, Vec2::Zero());
  std::vector<std::uint32_t> cur = finals;
  for (std::size_t g = gens; g-- > 0;) {
    const Generation& gen = m_generations[g];
    Vec2 sum = Vec2::Zero();
    for (std::uint32_t& k : cur) {
      sum += Vec2(gen.x[k], gen.y[k]);
      k = gen.parent[k];
    }
    mean[g] = sum / static_cast<double>(cur.size());
  }
  // The line closest to that mean (a real particle's path: wall-free by construction).
  std::vector<double> score(finals.size(), 0.0);
  cur = finals;
  for (std::size_t g = gens; g-- > 0;) {
    const Generation& gen = m_generations[g];
    for (std::size_t f = 0; f < cur.size(); ++f) {
      score[f] += (Vec2(gen.x[cur[f]], gen.y[cur[f]]) - mean[g]).squaredNorm();
      cur[f] = gen.parent[cur[f]];
    }
  }
  const std::size_t best =
      static_cast<std::size_t>(std::min_element(score.begin(), score.end()) - score.begin());
  std::vector<Vec2> line(gens);
  std::uint32_t k = finals[best];
  for (std::size_t g = gens; g-- > 0;) {
    const Generation& gen = m_generations[g];
    line[g] = Vec2(gen.x[k], gen.y[k]);
    k = gen.parent[k];
  }
  // The mean line where it keeps off the walls; where a stride of it would
  // touch one, the chosen particle's own points (wall-free) instead.
  std::vector<Vec2> path = mean;
  for (int pass = 0; pass < 8; ++pass) {
    bool changed = false;
    for (std::size_t g = 0; g < gens; ++g) {
      const bool bad =
          m_walls->wallAt(path[g]) || (g > 0 && m_walls->crosses(path[g - 1], path[g]));
      if (!bad) continue;
      if (path[g] != line[g]) {
        path[g] = line[g];
        changed = true;
      }
      if (g > 0 && path[g - 1] != line[g - 1]) {
        path[g - 1] = line[g - 1];
        changed = true;
      }
    }
    if (!changed) break;
  }
  const Particle& last = m_particles[finals[best]];
  out.reserve(m_epochs.size());
  std::size_t g = 0;
  double prevTurn = 0.0;
  for (std::size_t i = 0; i < m_epochs.size(); ++i) {
    while (g + 1 < gens && m_generations[g + 1].epoch <= i) ++g;
    const EpochRef& e = m_epochs[i];
    const EpochRef& a = m_epochs[m_generations[g].epoch];
    const Vec2 oa(a.x, a.y);
    const Vec2 o(e.x, e.y);
    MapPoint m;
    m.t = e.t;
    m.z = e.z;
    m.spread = e.spread;
    double turn = 0.0;
    if (g + 1 < gens) {
      // A similarity (turn and scale) maps the OEKF's stride onto the line's.
      const EpochRef& b = m_epochs[m_generations[g + 1].epoch];
      const Vec2 ob(b.x, b.y);
      const Vec2 dOekf = ob - oa;
      const Vec2 dLine = path[g + 1] - path[g];
      const double len = dOekf.norm();
      if (len > 0.05) {
        turn = std::atan2(dLine.y(), dLine.x()) - std::atan2(dOekf.y(), dOekf.x());
        m.p = path[g] + (dLine.norm() / len) * rotated(o - oa, turn);
      } else {
        const double span = b.t - a.t;
        const double f = span > 0.0 ? std::clamp((e.t - a.t) / span, 0.0, 1.0) : 1.0;
        m.p = path[g] + f * dLine;
        turn = prevTurn;
      }
    } else {
      turn = last.psi;
      m.p = path[g] + last.scale * rotated(o - oa, last.psi);
    }
    prevTurn = turn;
    m.yaw = wrapPi(static_cast<double>(e.yaw) + turn);
    out.push_back(m);
  }
  return out;
}

}  // namespace footnav::map
