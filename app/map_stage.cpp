#include "app/map_stage.hpp"

#include "app/run_host.hpp"
#include "app/walk.hpp"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <algorithm>
#include <cmath>

namespace footnav::app {

namespace {
constexpr auto kPublishInterval = std::chrono::milliseconds(200);  // the cloud at ~5 Hz
constexpr std::size_t kSnapshotParticles = 400;
const QString kStartFormat = QStringLiteral("footnav-start-pose/1");
}  // namespace

std::unique_ptr<MapStage> MapStage::make(const MapSetup& setup, const Walk& walk,
                                         const std::shared_ptr<Run>& run) {
  if (!setup.enabled() || !run) return nullptr;
  // As `footnav-cli process --plan` without --start: the truth's first row.
  const std::optional<map::MapStart> start =
      setup.start ? setup.start : mapStartFromTruth(walk.truth);
  if (!start) return nullptr;
  map::MapConfig cfg = setup.config;
  cfg.keepHistory = walk.origin() == Walk::Origin::File;
  std::shared_ptr<MapTrack> out(run, &run->map);  // shares the run's lifetime
  return std::make_unique<MapStage>(setup.walls, cfg, *start, std::move(out), walk.truthPeriod);
}

MapStage::MapStage(std::shared_ptr<const map::WallGrid> walls, const map::MapConfig& cfg,
                   const map::MapStart& start, std::shared_ptr<MapTrack> out, double restartPeriod)
    : m_walls(std::move(walls)),
      m_cfg(cfg),
      m_start(start),
      m_out(std::move(out)),
      m_filter(std::make_unique<map::MapFilter>(m_walls, m_cfg, m_start)),
      m_period(restartPeriod) {
  m_out->active.store(true);
  MapSnapshot s;
  s.start = m_start;
  s.total = static_cast<std::size_t>(m_cfg.particles);
  m_out->setSnapshot(std::move(s));
}

void MapStage::push(const NavEpoch& e) {
  std::uint32_t flags = e.detector.stance ? kMapStance : 0U;
  if (m_first) {
    m_first = false;
    m_t0 = e.t;
  } else if (m_period > 0.0) {
    // The walk starts again (the demo's loop): so does the filter, at the start pose.
    const auto segment = static_cast<long long>(std::floor((e.t - m_t0) / m_period));
    if (segment > m_segment) {
      m_segment = segment;
      m_reinitsBefore += m_filter->stats().reinits;
      m_filter = std::make_unique<map::MapFilter>(m_walls, m_cfg, m_start);
      m_lastReinits = 0;
      m_lastStrides = 0;
      flags |= kMapRestart;
    }
  }
  m_points.clear();
  m_filter->push(e, m_points);
  const map::MapStats& st = m_filter->stats();
  const bool lost = st.reinits > m_lastReinits;
  if (lost) flags |= kMapReinit;
  for (const map::MapPoint& m : m_points) {
    MapRec r;
    r.t = m.t;
    r.x = m.p.x();
    r.y = m.p.y();
    r.z = m.z;
    r.yawDeg = m.yaw * kRadToDeg;
    r.spread = static_cast<float>(m.spread);
    r.alive = static_cast<std::uint32_t>(st.alive);
    r.flags = flags;
    m_out->live.append(r);
  }
  if (lost) {
    m_lastReinits = st.reinits;
    m_lastReinitT = e.t;
    publish(e.t);  // the banner should not wait for the next snapshot
  } else if (st.strides != m_lastStrides || (flags & kMapRestart) != 0) {
    m_lastStrides = st.strides;
    if (std::chrono::steady_clock::now() - m_lastPublish >= kPublishInterval) publish(e.t);
  }
}

void MapStage::finish(bool smooth) {
  m_filter->finish();
  const std::size_t n = m_out->live.size();
  if (smooth && m_cfg.keepHistory && m_period <= 0.0) {
    const std::vector<map::MapPoint> points = m_filter->smoothedTrack();
    for (std::size_t i = 0; i < points.size() && i < n; ++i) {
      MapRec r = m_out->live[i];
      r.t = points[i].t;
      r.x = points[i].p.x();
      r.y = points[i].p.y();
      r.z = points[i].z;
      r.yawDeg = points[i].yaw * kRadToDeg;
      m_out->smoothed.append(r);
    }
    m_out->smoothedReady.store(m_out->smoothed.size() == n, std::memory_order_release);
  }
  publish(n > 0 ? m_out->live[n - 1].t : 0.0);
}

void MapStage::publish(double t) {
  m_lastPublish = std::chrono::steady_clock::now();
  const map::MapStats& st = m_filter->stats();
  MapSnapshot s;
  s.t = t;
  const auto& particles = m_filter->particles();
  const std::size_t step =
      std::max<std::size_t>(1, (st.alive + kSnapshotParticles - 1) / kSnapshotParticles);
  std::size_t k = 0;
  double mx = 0.0;
  double my = 0.0;
  for (const map::Particle& q : particles) {
    if (!q.alive) continue;
    mx += q.x;
    my += q.y;
    if (k++ % step == 0) {
      s.particles.push_back({static_cast<float>(q.x), static_cast<float>(q.y)});
    }
  }
  if (st.alive > 0) s.mean = {mx / double(st.alive), my / double(st.alive)};
  s.spread = st.spread;
  s.alive = st.alive;
  s.total = particles.size();
  s.strides = st.strides;
  s.resamplings = st.resamplings;
  s.recoveries = st.recoveries;
  s.reinits = m_reinitsBefore + st.reinits;
  s.lastReinitT = m_lastReinitT;
  s.start = m_start;
  m_out->setSnapshot(std::move(s));
}

io::TrackRow toTrackRow(const MapRec& r) {
  io::TrackRow row;
  row.t = r.t;
  row.p = Vec3(r.x, r.y, r.z);
  row.rpyDeg = Vec3(0.0, 0.0, r.yawDeg);
  row.zupt = r.has(kMapStance);
  return row;
}

// ----- The start pose beside the walk -----------------------------------------

QString startPosePath(const QString& walkPath) {
  return walkPath + QStringLiteral(".footnav-start.json");
}

std::optional<map::MapStart> readStartPose(const QString& walkPath, QString* error) {
  if (error) error->clear();
  const QString path = startPosePath(walkPath);
  QFile f(path);
  if (!f.exists()) return std::nullopt;
  auto fail = [&](const QString& why) -> std::optional<map::MapStart> {
    if (error) *error = path + QStringLiteral(": ") + why;
    return std::nullopt;
  };
  if (!f.open(QIODevice::ReadOnly)) return fail(QStringLiteral("cannot be read"));
  QJsonParseError perr{};
  const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &perr);
  if (perr.error != QJsonParseError::NoError || !doc.isObject())
    return fail(QStringLiteral("not a JSON object (%1)").arg(perr.errorString()));
  const QJsonObject o = doc.object();
  if (o.value("format").toString() != kStartFormat)
    return fail(QStringLiteral("'format' must be \"%1\"").arg(kStartFormat));
  map::MapStart s;
  for (const char* key : {"x_m", "y_m", "yaw_deg"}) {
    const QJsonValue v = o.value(QLatin1String(key));
    if (!v.isDouble() || !std::isfinite(v.toDouble()))
      return fail(QStringLiteral("'%1' must be a number").arg(QLatin1String(key)));
  }
  s.position = map::Vec2(o.value("x_m").toDouble(), o.value("y_m").toDouble());
  s.yawDeg = o.value("yaw_deg").toDouble();
  return s;
}

bool writeStartPose(const QString& walkPath, const map::MapStart& start, const QString& planPath,
                    int wallThreshold, QString* error) {
  QJsonObject o;
  o["format"] = kStartFormat;
  o["x_m"] = start.position.x();
  o["y_m"] = start.position.y();
  o["yaw_deg"] = start.yawDeg;
  if (!planPath.isEmpty()) o["plan"] = QFileInfo(planPath).fileName();
  o["wall_threshold"] = wallThreshold;
  QSaveFile f(startPosePath(walkPath));
  if (!f.open(QIODevice::WriteOnly) ||
      f.write(QJsonDocument(o).toJson(QJsonDocument::Indented)) < 0 || !f.commit()) {
    if (error) *error = f.fileName() + QStringLiteral(": cannot write the start pose");
    return false;
  }
  return true;
}

}  // namespace footnav::app
