#include "ui/floor_plan_view.hpp"

#include "ui/plan_calibration.hpp"
#include "ui/theme.hpp"

#include <QEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace footnav::ui {

namespace {
constexpr double kMinScale = 2.0;  // px per m
constexpr double kMaxScale = 4000.0;
constexpr double kTolerancePx = 1.5;  // decimation of tracks, in screen pixels at build scale

double niceStep(double raw) {
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * mag >= raw) return m * mag;
  }
  return 10.0 * mag;
}

QPointF worldPos(const app::EstRec& r) { return {r.p[0], r.p[1]}; }

/// A heading arrow from `s` (screen), `yawDeg` CCW from east, in `c`.
void drawHeading(QPainter& p, QPointF s, double yawDeg, double len, const QColor& c) {
  const double yaw = yawDeg * kDegToRad;
  const QPointF dir(std::cos(yaw), -std::sin(yaw));  // screen y is down
  p.setPen(QPen(c, 2.0, Qt::SolidLine, Qt::RoundCap));
  const QPointF tip = s + dir * len;
  p.drawLine(s, tip);
  const QPointF side(-dir.y(), dir.x());
  const QPointF head[3] = {tip + dir * 4, tip - dir * 5 + side * 4.5, tip - dir * 5 - side * 4.5};
  p.setBrush(c);
  p.drawPolygon(head, 3);
}
}  // namespace

FloorPlanView::FloorPlanView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setMinimumSize(240, 200);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setCursor(Qt::OpenHandCursor);
  retranslateUi();
}

void FloorPlanView::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() == QEvent::LanguageChange) retranslateUi();
}

void FloorPlanView::retranslateUi() {
  setToolTip(
      tr("Drag to pan, wheel to zoom, double-click to fit, click a track to move the cursor"));
}

QTransform FloorPlanView::transform() const {
  // World ENU (y up) to screen (y down), m_center at the widget's centre.
  QTransform t;
  t.translate(width() / 2.0, height() / 2.0);
  t.scale(m_scale, -m_scale);
  t.translate(-m_center.x(), -m_center.y());
  return t;
}

QPointF FloorPlanView::worldToScreen(QPointF w) const { return transform().map(w); }
QPointF FloorPlanView::screenToWorld(QPointF s) const { return transform().inverted().map(s); }

void FloorPlanView::resetTracks() {
  for (Track& t : m_tracks) t = Track{};
  m_map = Track{};
  m_tolerance = kTolerancePx / m_scale;
}

void FloorPlanView::extendTracks() {
  if (!m_state.run) return;
  const auto& ep = m_state.run->epochs;
  const std::size_t n = m_state.epochs;
  const double tol2 = m_tolerance * m_tolerance;
  // One pass over the epochs for all three tracks (an epoch is 168 bytes:
  // three passes read an hour's 60 MB three times), chunk span by chunk span.
  std::size_t from = n;
  for (const Track& tr : m_tracks) from = std::min(from, tr.consumed);
  std::array<QPointF, kEstimatorCount> last{};
  std::array<bool, kEstimatorCount> have{};
  for (std::size_t e = 0; e < kEstimatorCount; ++e) {
    have[e] = !m_tracks[e].world.isEmpty();
    if (have[e]) last[e] = m_tracks[e].world.last();
    // A whole walk at once (a replay): room for what it may keep, so the
    // arrays do not grow by copying (the pages past what is used stay untouched).
    if (n - from > 50000) {
      m_tracks[e].world.reserve(static_cast<std::size_t>(m_tracks[e].world.size()) +
                                (n - from) / 2);
      m_tracks[e].index.reserve(m_tracks[e].index.size() + (n - from) / 2);
    }
  }
  std::size_t i = from;
  forEachSpan(ep, from, n, [&](const app::EpochRec* rec, std::size_t count) {
    for (const app::EpochRec* end = rec + count; rec != end; ++rec, ++i) {
      for (std::size_t e = 0; e < kEstimatorCount; ++e) {
        Track& tr = m_tracks[e];
        if (i < tr.consumed) continue;
        const app::EstRec& est = rec->est[e];
        const QPointF p(est.p[0], est.p[1]);
        // A gap in the data: the estimators held their state; the line
        // breaks and starts again at the first epoch after it.
        if (rec->has(app::kFlagGap)) {
          tr.gapPending = have[e];
          continue;
        }
        const bool resumed = tr.gapPending;
        if (resumed) {
          tr.gapPending = false;
          tr.breaks.push_back(tr.world.size());
        }
        if (!have[e]) {
          tr.minX = tr.maxX = p.x();
          tr.minY = tr.maxY = p.y();
          have[e] = true;
        } else {
          const double dx = p.x() - last[e].x(), dy = p.y() - last[e].y();
          if (!resumed && dx * dx + dy * dy < tol2) continue;
          tr.minX = std::min(tr.minX, p.x());
          tr.maxX = std::max(tr.maxX, p.x());
          tr.minY = std::min(tr.minY, p.y());
          tr.maxY = std::max(tr.maxY, p.y());
        }
        last[e] = p;
        tr.world.append(est.p[0], est.p[1]);
        tr.index.push_back(static_cast<std::uint32_t>(i));
      }
    }
  });
  for (Track& tr : m_tracks) tr.consumed = std::max(tr.consumed, n);
}

void FloorPlanView::extendMapTrack() {
  if (!m_state.run || m_mapCount <= m_map.consumed) return;
  const auto& recs = m_state.run->map.best();
  const double tol2 = m_tolerance * m_tolerance;
  Track& tr = m_map;
  std::size_t i = tr.consumed;
  forEachSpan(recs, tr.consumed, m_mapCount, [&](const app::MapRec* rec, std::size_t count) {
    for (const app::MapRec* end = rec + count; rec != end; ++rec, ++i) {
      const QPointF p(rec->x, rec->y);
      if (tr.world.isEmpty()) {
        tr.minX = tr.maxX = p.x();
        tr.minY = tr.maxY = p.y();
      } else {
        const QPointF last = tr.world.last();
        const double dx = p.x() - last.x(), dy = p.y() - last.y();
        // A restart at the start pose (the demo's loop) is a jump, not a line.
        if (rec->has(app::kMapRestart)) {
          tr.breaks.push_back(tr.world.size());
        } else if (dx * dx + dy * dy < tol2) {
          continue;
        }
        tr.minX = std::min(tr.minX, p.x());
        tr.maxX = std::max(tr.maxX, p.x());
        tr.minY = std::min(tr.minY, p.y());
        tr.maxY = std::max(tr.maxY, p.y());
      }
      tr.world.append(static_cast<float>(rec->x), static_cast<float>(rec->y));
      tr.index.push_back(static_cast<std::uint32_t>(i));
    }
  });
  tr.consumed = m_mapCount;
}

void FloorPlanView::setState(const ViewState& state) {
  const bool newRun = state.run.get() != m_run;
  const bool newWalk = state.walk.get() != m_state.walk.get();
  m_state = state;
  const bool smoothed = state.run && state.run->map.smoothedReady.load(std::memory_order_acquire);
  if (newRun || newWalk) {
    m_run = state.run.get();
    resetTracks();
    if (newWalk) m_userView = false;
  } else if (smoothed != m_mapSmoothed) {
    m_map = Track{};  // the smoothed track replaces the live one
  }
  m_mapSmoothed = smoothed;
  m_mapCount = state.run && state.run->map.active.load() ? state.run->map.best().size() : 0;
  if (state.run && state.run->map.active.load())
    m_mapSnap = state.run->map.snapshot();
  else
    m_mapSnap = app::MapSnapshot{};
  extendTracks();
  extendMapTrack();
  if (!m_userView && !m_follow) fitAll();
  if (m_follow) followCursor();
  update();
}

void FloorPlanView::setCursorTime(double t) {
  if (t == m_cursor) return;
  m_cursor = t;
  if (m_follow) followCursor();
  update();
}

void FloorPlanView::followCursor() {
  if (!m_state.run || m_state.epochs == 0) return;
  m_center = worldPos(m_state.run->epochs[m_state.epochAt(m_cursor)].est[2]);
}

void FloorPlanView::setTrackVisible(std::size_t e, bool visible) {
  m_visible.at(e) = visible;
  update();
}
void FloorPlanView::setTruthVisible(bool v) {
  m_truthVisible = v;
  update();
}
void FloorPlanView::setFootfallsVisible(bool v) {
  m_footfalls = v;
  update();
}
void FloorPlanView::setImageVisible(bool v) {
  m_imageVisible = v;
  update();
}

void FloorPlanView::setFollow(bool follow) {
  if (follow == m_follow) return;
  m_follow = follow;
  if (follow) followCursor();
  emit followChanged(follow);
  update();
}

bool FloorPlanView::setPlanImage(const QString& path, const QRectF& world) {
  m_svg.reset();
  m_raster = QImage();
  if (path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive)) {
    auto svg = std::make_unique<QSvgRenderer>(path);
    if (!svg->isValid()) return false;
    m_svg = std::move(svg);
  } else {
    m_raster = QImage(path);
    if (m_raster.isNull()) return false;
  }
  m_imageWorld = world;
  m_imageToWorld.reset();
  ++m_imageId;
  update();
  return true;
}

bool FloorPlanView::setPlanImage(const QString& path, const QTransform& imageToWorld) {
  if (!setPlanImage(path, QRectF())) return false;
  const QSizeF size = m_svg ? QSizeF(m_svg->defaultSize()) : QSizeF(m_raster.size());
  m_imageToWorld = imageToWorld;
  m_imageWorld = imageToWorld.mapRect(QRectF(QPointF(0, 0), size));
  return true;
}

void FloorPlanView::setBeforeTracks(const std::array<QPolygonF, kEstimatorCount>& tracks) {
  m_before = tracks;
  ++m_imageId;  // the cached layer holds them
  update();
}

bool FloorPlanView::hasBeforeTracks() const {
  return std::any_of(m_before.begin(), m_before.end(),
                     [](const QPolygonF& p) { return !p.isEmpty(); });
}

int FloorPlanView::beforeTrackPoints(std::size_t e) const {
  return static_cast<int>(m_before.at(e).size());
}

void FloorPlanView::setEditedCheckpoints(const std::vector<Checkpoint>& cps,
                                         const std::vector<double>& dist) {
  m_editedCps = cps;
  m_cpDistances = dist;
  ++m_imageId;
  update();
}

void FloorPlanView::clearPlanImage() {
  if (!m_svg && m_raster.isNull()) return;
  m_svg.reset();
  m_raster = QImage();
  ++m_imageId;
  update();
}

QRectF FloorPlanView::dataBounds() {
  QRectF b;
  auto add = [&b](QPointF p) {
    b = b.isNull() ? QRectF(p, QSizeF(1e-3, 1e-3)) : b.united(QRectF(p, QSizeF(1e-3, 1e-3)));
  };
  for (std::size_t e = 0; e < kEstimatorCount; ++e) {
    const Track& tr = m_tracks[e];
    if (!m_visible[e] || tr.world.isEmpty()) continue;
    add({tr.minX, tr.minY});
    add({tr.maxX, tr.maxY});
  }
  if (m_mapVisible && !m_map.world.isEmpty()) {
    add({m_map.minX, m_map.minY});
    add({m_map.maxX, m_map.maxY});
  }
  if (m_state.walk) {
    const auto& truth = m_state.walk->truth;
    if (m_truthBoundsWalk.lock() != m_state.walk || m_truthBoundsCount != truth.size()) {
      m_truthBoundsWalk = m_state.walk;
      m_truthBoundsCount = truth.size();
      m_truthBounds = QRectF();
      for (const TruthPoint& t : truth) {
        const QRectF r(QPointF(t.p.x(), t.p.y()), QSizeF(1e-3, 1e-3));
        m_truthBounds = m_truthBounds.isNull() ? r : m_truthBounds.united(r);
      }
    }
    if (!m_truthBounds.isNull()) {
      add(m_truthBounds.topLeft());
      add(m_truthBounds.bottomRight());
    }
    if (!m_editedCps)
      for (const Checkpoint& c : m_state.walk->checkpoints) add({c.x, c.y});
  }
  if (m_editedCps)
    for (const Checkpoint& c : *m_editedCps) add({c.x, c.y});
  if ((m_svg || !m_raster.isNull()) && m_imageVisible) {
    b = b.isNull() ? m_imageWorld : b.united(m_imageWorld);
  }
  return b;
}

void FloorPlanView::fitAll() {
  QRectF b = dataBounds();
  if (b.isNull() || b.width() + b.height() <= 0) b = QRectF(-2, -2, 4, 4);
  const double margin = 0.08;
  const double w = std::max(b.width(), 1.0) * (1 + 2 * margin);
  const double h = std::max(b.height(), 1.0) * (1 + 2 * margin);
  const double s = std::clamp(std::min(width() / w, height() / h), kMinScale, kMaxScale);
  m_center = b.center();
  if (std::abs(s - m_scale) / m_scale > 0.02) {
    m_scale = s;
    if (m_tolerance > 2 * kTolerancePx / m_scale || m_tolerance < 0.25 * kTolerancePx / m_scale) {
      resetTracks();
      extendTracks();
    }
  }
  update();
}

void FloorPlanView::prepareForWalk() {
  const QSize device = size() * devicePixelRatioF();
  m_trackRaster.prepare(device.width(), device.height());
  for (PixelSets& sets : m_layerDrawn) sets.prepare(width(), height());
  m_layerMapDrawn.prepare(width(), height());
}

int FloorPlanView::trackPoints(std::size_t e) const {
  return static_cast<int>(m_tracks.at(e).world.size());
}

QPointF FloorPlanView::markerPosition(std::size_t e) const {
  if (!m_state.run || m_state.epochs == 0) return {};
  return worldPos(m_state.run->epochs[m_state.epochAt(m_cursor)].est[e]);
}

// ----- The map estimator (issue 14) --------------------------------------------

bool FloorPlanView::setPlanImage(const QImage& image, const QTransform& imageToWorld) {
  if (image.isNull()) return false;
  m_svg.reset();
  m_raster = image;
  m_imageToWorld = imageToWorld;
  m_imageWorld = imageToWorld.mapRect(QRectF(QPointF(0, 0), QSizeF(image.size())));
  ++m_imageId;
  update();
  return true;
}

void FloorPlanView::setMapVisible(bool visible) {
  m_mapVisible = visible;
  update();
}

void FloorPlanView::setWalls(std::shared_ptr<const map::WallGrid> walls) {
  m_walls = std::move(walls);
  m_wallImage = QImage();
  if (m_walls && !m_walls->empty()) {
    // One pixel per wall cell, translucent red: exactly the cells the filter tests.
    m_wallImage = QImage(m_walls->width(), m_walls->height(), QImage::Format_ARGB32_Premultiplied);
    m_wallImage.fill(Qt::transparent);
    const QRgb wall = qPremultiply(qRgba(0xE0, 0x20, 0x20, 150));
    for (int j = 0; j < m_walls->height(); ++j) {
      auto* row = reinterpret_cast<QRgb*>(m_wallImage.scanLine(j));
      for (int i = 0; i < m_walls->width(); ++i) {
        if (m_walls->cell(i, j)) row[i] = wall;
      }
    }
    // Cell (i, j) covers pixel (i, j) of the plan: the plan's calibration.
    const map::PlanFrame& f = m_walls->frame();
    PlanCalibration cal;
    cal.metresPerPixel = f.metresPerPixel;
    cal.originPx = QPointF(f.originU, f.originV);
    cal.rotationDeg = f.rotationDeg;
    m_wallToWorld = cal.imageToLocal();
  }
  ++m_imageId;
  update();
}

void FloorPlanView::setWallsVisible(bool visible) {
  m_wallsVisible = visible;
  update();
}

void FloorPlanView::setStartPose(std::optional<map::MapStart> start) {
  m_startPose = start;
  update();
}

void FloorPlanView::setStartMode(bool on) {
  if (on == m_startMode) return;
  m_startMode = on;
  m_startDragging = false;
  setCursor(on ? Qt::CrossCursor : Qt::OpenHandCursor);
  if (on) setFocus(Qt::OtherFocusReason);
  emit startModeChanged(on);
  update();
}

std::optional<app::MapRec> FloorPlanView::mapAtCursor() const {
  if (!m_state.run || m_mapCount == 0 || m_state.epochs == 0) return std::nullopt;
  // One record per epoch, in the same order (app/map_stage.cpp).
  const std::size_t i = std::min(m_state.epochAt(m_cursor), m_mapCount - 1);
  return m_state.run->map.best()[i];
}

void FloorPlanView::paintMapMarkers(QPainter& p) const {
  if (!m_mapVisible) return;
  const std::optional<app::MapRec> r = mapAtCursor();
  if (!r) return;
  const QColor c = theme::mapColor();
  // Live at the newest epoch: the particle cloud; elsewhere its spread.
  const bool atHead = std::abs(m_mapSnap.t - r->t) < 0.5 && !m_mapSnap.particles.empty();
  if (atHead) {
    QColor dot = c;
    dot.setAlpha(150);
    p.setPen(QPen(dot, 2.5, Qt::SolidLine, Qt::RoundCap));
    QPolygonF pts;
    pts.reserve(static_cast<qsizetype>(m_mapSnap.particles.size()));
    for (const auto& q : m_mapSnap.particles) pts.append(worldToScreen({q[0], q[1]}));
    p.drawPoints(pts);
  }
  const QPointF s = worldToScreen({r->x, r->y});
  const double radius = std::max(3.0, double(r->spread) * m_scale);
  QColor fill = c;
  fill.setAlpha(40);
  p.setPen(QPen(c, 1.2, Qt::DashLine));
  p.setBrush(fill);
  p.drawEllipse(s, radius, radius);
  drawHeading(p, s, r->yawDeg, 26.0, c.darker(140));
  p.setPen(QPen(Qt::white, 2.0));
  p.setBrush(c);
  p.drawRect(QRectF(s.x() - 6, s.y() - 6, 12, 12));
}

void FloorPlanView::paintStartPose(QPainter& p) const {
  std::optional<map::MapStart> start = m_startPose;
  if (!start && m_state.run && m_state.run->map.active.load()) start = m_mapSnap.start;
  QPointF at;
  double yawDeg = 0.0;
  if (m_startMode && m_startDragging) {
    at = m_startPress;
    const QPointF d = m_startNow - m_startPress;
    yawDeg = std::hypot(d.x(), d.y()) > 1e-9 ? std::atan2(d.y(), d.x()) * kRadToDeg
                                             : (start ? start->yawDeg : 0.0);
  } else if (start) {
    at = QPointF(start->position.x(), start->position.y());
    yawDeg = start->yawDeg;
  } else {
    return;
  }
  const QPointF s = worldToScreen(at);
  const double yaw = yawDeg * kDegToRad;
  const QPointF dir(std::cos(yaw), -std::sin(yaw));
  const QPointF side(-dir.y(), dir.x());
  const QColor c = theme::mapColor().darker(130);
  p.setPen(QPen(c, 2.0));
  p.setBrush(QColor(255, 255, 255, 220));
  p.drawEllipse(s, 8.0, 8.0);
  const QPointF tip = s + dir * 34.0;
  p.drawLine(s + dir * 8.0, tip);
  const QPointF head[3] = {tip + dir * 5, tip - dir * 6 + side * 5.5, tip - dir * 6 - side * 5.5};
  p.setBrush(c);
  p.drawPolygon(head, 3);
  p.drawText(s + QPointF(10, 16), tr("start %1°").arg(yawDeg, 0, 'f', 0));
}

// ----- Painting --------------------------------------------------------------

void FloorPlanView::updateLayer() {
  const qreal dpr = devicePixelRatioF();
  LayerKey key{m_center,     m_scale,        size(),        m_state.run.get(), m_state.walk.get(),
               m_visible,    m_truthVisible, m_footfalls,   m_imageVisible,    m_imageId,
               m_mapVisible, m_mapSmoothed,  m_wallsVisible};
  const bool rebuild = !(key == m_layerKey) || m_layer.isNull();
  if (rebuild) {
    m_layerKey = key;
    // The same image again when it fits: the layer is filled over, and a new
    // one would take fresh pages (a fault each) at every pan step.
    if (m_layer.size() != size() * dpr || m_layer.devicePixelRatio() != dpr) {
      m_layer = QImage(size() * dpr, QImage::Format_ARGB32_Premultiplied);
      m_layer.setDevicePixelRatio(dpr);
    }
    m_layerPoints.fill(0);
    m_layerStances = 0;
    m_layerMapPoints = 0;
    for (PixelSets& sets : m_layerDrawn) sets.reset(width(), height());
    m_layerMapDrawn.reset(width(), height());
  }
  if (rebuild) {
    QPainter p(&m_layer);
    p.setRenderHint(QPainter::Antialiasing, true);
    p.fillRect(rect(), QColor(0xFA, 0xFA, 0xF8));
    paintBackground(p);
    paintGrid(p);
    paintReference(p);
  }
  // Only what arrived since the layer was drawn (a live walk grows at the end).
  // The tracks go straight into the layer's pixels, with no painter on it.
  paintTracks(m_layerPoints);
  for (std::size_t e = 0; e < kEstimatorCount; ++e) m_layerPoints[e] = m_tracks[e].world.size();
  if (m_mapVisible) {  // the map track above the three filters
    m_trackRaster.begin(&m_layer);
    paintTrack(m_map, m_layerMapPoints, m_layerMapDrawn, theme::mapColor(),
               2.6 * m_layer.devicePixelRatio());
  }
  m_layerMapPoints = m_map.world.size();
  const std::size_t stances = m_state.stances;
  if (m_footfalls) paintFootfalls(m_layerStances, stances);
  m_layerStances = stances;
}

void FloorPlanView::paintEvent(QPaintEvent*) {
  updateLayer();
  QPainter p(this);
  p.drawImage(0, 0, m_layer);
  p.setRenderHint(QPainter::Antialiasing, true);
  paintMarkers(p);
  paintMapMarkers(p);
  paintStartPose(p);
  paintOverlay(p);
}

void FloorPlanView::paintBackground(QPainter& p) const {
  paintPlanImage(p);
  if (m_wallsVisible && !m_wallImage.isNull()) {  // the walls the map estimator uses
    p.save();
    p.setTransform(m_wallToWorld * transform(), true);
    p.drawImage(QPointF(0, 0), m_wallImage);
    p.restore();
  }
  // The previous run, faint, so a user sees what a parameter change did.
  p.save();
  p.setTransform(transform(), true);
  for (std::size_t e = 0; e < kEstimatorCount; ++e) {
    if (m_before[e].size() < 2) continue;
    QColor c = theme::estimatorColor(e);
    c.setAlpha(70);
    QPen pen(c, 1.6, Qt::DotLine);
    pen.setCosmetic(true);
    p.setPen(pen);
    p.drawPolyline(m_before[e]);
  }
  p.restore();
}

void FloorPlanView::paintPlanImage(QPainter& p) const {
  if (!m_imageVisible || (!m_svg && m_raster.isNull())) return;
  if (m_imageToWorld) {
    p.save();
    p.setTransform(*m_imageToWorld * transform(), true);
    p.setRenderHint(QPainter::SmoothPixmapTransform, true);
    if (m_svg) {
      m_svg->render(&p, QRectF(QPointF(0, 0), QSizeF(m_svg->defaultSize())));
    } else {
      p.drawImage(QPointF(0, 0), m_raster);
    }
    p.restore();
    return;
  }
  const QRectF screen = transform().mapRect(m_imageWorld);
  if (m_svg) {
    m_svg->render(&p, screen);
  } else {
    p.drawImage(screen, m_raster);
  }
}

void FloorPlanView::paintGrid(QPainter& p) const {
  const QPointF a = screenToWorld(QPointF(0, height()));
  const QPointF b = screenToWorld(QPointF(width(), 0));
  const double step = std::max(niceStep(40.0 / m_scale), 0.1);
  const bool strongMetres = step < 1.0;
  QPen minor(QColor(0, 0, 0, 22), 1.0);
  QPen major(QColor(0, 0, 0, 45), 1.0);
  QFont f = font();
  f.setPointSizeF(f.pointSizeF() - 2);
  p.setFont(f);
  // Ticks at k * step (not summed, which drifts: "-2.776e-16" for 0).
  const auto tick = [step](double k) {
    const double v = k * step;
    return std::abs(v) < step * 1e-6 ? 0.0 : v;
  };
  for (double k = std::ceil(a.x() / step), x = tick(k); x <= b.x(); x = tick(++k)) {
    const bool isMajor = strongMetres && std::abs(x - std::round(x)) < 1e-6;
    p.setPen(isMajor || !strongMetres ? major : minor);
    const double sx = worldToScreen({x, 0}).x();
    p.drawLine(QPointF(sx, 0), QPointF(sx, height()));
    p.setPen(QColor(0x70, 0x74, 0x7A));
    p.drawText(QPointF(sx + 2, height() - 3), QString::number(x, 'g', 4));
  }
  for (double k = std::ceil(a.y() / step), y = tick(k); y <= b.y(); y = tick(++k)) {
    const bool isMajor = strongMetres && std::abs(y - std::round(y)) < 1e-6;
    p.setPen(isMajor || !strongMetres ? major : minor);
    const double sy = worldToScreen({0, y}).y();
    p.drawLine(QPointF(0, sy), QPointF(width(), sy));
    p.setPen(QColor(0x70, 0x74, 0x7A));
    p.drawText(QPointF(3, sy - 2), QString::number(y, 'g', 4));
  }
}

void FloorPlanView::paintReference(QPainter& p) const {
  if (m_state.walk) paintTruth(p);
  paintCheckpoints(p);
}

void FloorPlanView::paintTruth(QPainter& p) const {
  const auto& truth = m_state.walk->truth;
  if (m_truthVisible && truth.size() > 1) {
    QPolygonF poly;
    QPointF last(1e300, 1e300);
    const double tol = 0.5 / m_scale;
    for (const TruthPoint& t : truth) {
      const QPointF w(t.p.x(), t.p.y());
      if (std::abs(w.x() - last.x()) + std::abs(w.y() - last.y()) < tol) continue;
      poly.append(w);
      last = w;
    }
    QPen pen(theme::truthColor(), 1.6, Qt::DashLine);
    pen.setCosmetic(true);
    p.save();
    p.setTransform(transform(), true);
    p.setPen(pen);
    p.drawPolyline(poly);
    p.restore();
  }
}

void FloorPlanView::paintCheckpoints(QPainter& p) const {
  static const std::vector<Checkpoint> kNone;
  const auto& cps = m_editedCps ? *m_editedCps : m_state.walk ? m_state.walk->checkpoints : kNone;
  QFont f = font();
  f.setPointSizeF(f.pointSizeF() - 1);
  f.setBold(true);
  p.setFont(f);
  // A point the walk passes again (a looped route) is drawn and labelled once:
  // one within 5 cm of an earlier one with the same label. The earlier ones
  // are found through a 5 cm grid (an hour's laps give ~1500 checkpoints).
  constexpr double kNear = 0.05;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
  auto cellKey = [](std::int64_t cx, std::int64_t cy) {
    return (static_cast<std::uint64_t>(cx) << 32) ^ static_cast<std::uint64_t>(cy & 0xFFFFFFFF);
  };
  auto revisit = [&](std::size_t i) {
    const Checkpoint& c = cps[i];
    if (!std::isfinite(c.x) || !std::isfinite(c.y)) return false;  // never near anything
    // Clamped cells only gather candidates; the distance decides.
    auto cell = [](double v) {
      return static_cast<std::int64_t>(std::clamp(std::floor(v / kNear), -1e15, 1e15));
    };
    const std::int64_t cx = cell(c.x), cy = cell(c.y);
    bool seen = false;
    for (std::int64_t gx = cx - 1; gx <= cx + 1 && !seen; ++gx) {
      for (std::int64_t gy = cy - 1; gy <= cy + 1 && !seen; ++gy) {
        const auto it = grid.find(cellKey(gx, gy));
        if (it == grid.end()) continue;
        for (const std::size_t j : it->second) {
          if (std::hypot(cps[j].x - c.x, cps[j].y - c.y) < kNear && cps[j].label == c.label) {
            seen = true;
            break;
          }
        }
      }
    }
    grid[cellKey(cx, cy)].push_back(i);
    return seen;
  };
  for (std::size_t i = 0; i < cps.size(); ++i) {
    if (revisit(i)) continue;
    const QPointF s = worldToScreen({cps[i].x, cps[i].y});
    p.setPen(QPen(theme::truthColor(), 1.5));
    p.setBrush(QColor(255, 255, 255, 220));
    p.drawRect(QRectF(s.x() - 5, s.y() - 5, 10, 10));
    p.drawLine(s + QPointF(-3, 0), s + QPointF(3, 0));
    p.drawLine(s + QPointF(0, -3), s + QPointF(0, 3));
    const QString label = cps[i].label.empty() ? QStringLiteral("P%1").arg(i + 1)
                                               : QString::fromStdString(cps[i].label);
    const bool known = i < m_cpDistances.size() && std::isfinite(m_cpDistances[i]);
    p.drawText(s + QPointF(8, -6),
               known ? tr("%1 (%2 m)").arg(label).arg(m_cpDistances[i], 0, 'f', 2) : label);
  }
}

namespace {
/// The pixel of a screen coordinate (pixels far off screen share the border).
int pixelOf(double v) { return static_cast<int>(std::clamp(std::floor(v), -1.0e6, 1.0e6)); }
/// A pixel, packed.
std::uint64_t pixelKey(int x, int y) {
  return (std::uint64_t{static_cast<std::uint32_t>(x + 1000000)} << 32) |
         static_cast<std::uint32_t>(y + 1000000);
}
/// An undirected pixel-to-pixel segment, packed.
std::uint64_t segmentKey(std::uint64_t a, std::uint64_t b) {
  if (b < a) std::swap(a, b);
  return a * 0x9E3779B97F4A7C15ULL ^ (b + 0x7F4A7C159E3779B9ULL + (a << 6) + (a >> 2));
}
}  // namespace

void FloorPlanView::paintTracks(const std::array<qsizetype, kEstimatorCount>& from) {
  if (!m_state.run) return;
  m_trackRaster.begin(&m_layer);
  for (std::size_t e = 0; e < kEstimatorCount; ++e) {
    if (!m_visible[e]) continue;
    // Round caps and joins, antialiased (TrackRaster): the look of a QPen
    // of this width with Qt::RoundCap and Qt::RoundJoin.
    const double width = (e == 2 ? 2.4 : 1.8) * m_layer.devicePixelRatio();
    paintTrack(m_tracks[e], from[e], m_layerDrawn[e], theme::estimatorColor(e), width);
  }
}

void FloorPlanView::paintTrack(const Track& tr, qsizetype from, PixelSets& drawn,
                               const QColor& color, double width) {
  const qsizetype start = std::max<qsizetype>(0, from - 1);  // join the drawn part
  if (tr.world.size() - start < 2) return;
  const QTransform t = transform();
  const double dpr = m_layer.devicePixelRatio();
  // Runs of segments not yet on the layer, in screen coordinates; a segment
  // between two pixels already joined is skipped and ends a run.
  // t is a scale and a translation: QTransform::map's arithmetic, inline.
  const double m11 = t.m11(), m22 = t.m22(), tdx = t.dx(), tdy = t.dy();
  const bool scaleOnly = t.type() <= QTransform::TxScale;
  auto map = [&](const QPointF& w) {
    return scaleOnly ? QPointF(w.x() * m11 + tdx, w.y() * m22 + tdy) : t.map(w);
  };
  QPointF prev = map(tr.world[start]);
  int prevX = pixelOf(prev.x()), prevY = pixelOf(prev.y());
  auto nextBreak = std::upper_bound(tr.breaks.begin(), tr.breaks.end(), start);
  for (qsizetype i = start + 1; i < tr.world.size(); ++i) {
    const QPointF s = map(tr.world[i]);
    const int x = pixelOf(s.x()), y = pixelOf(s.y());
    if (nextBreak != tr.breaks.end() && *nextBreak == i) {  // no line across a gap
      ++nextBreak;
      m_trackRaster.endRun();
    } else if ((x == prevX && y == prevY) ||
               drawn.insertStep(prevX, prevY, x, y,
                                segmentKey(pixelKey(prevX, prevY), pixelKey(x, y)))) {
      m_trackRaster.segment(prev * dpr, s * dpr, width);
    } else {
      m_trackRaster.endRun();  // this pixel step is on the layer already
    }
    prev = s;
    prevX = x;
    prevY = y;
  }
  m_trackRaster.flush(color);
}

void FloorPlanView::paintFootfalls(std::size_t from, std::size_t to) {
  if (!m_state.run || to <= from) return;
  const auto& st = m_state.run->stances;
  const QTransform t = transform();
  const double dpr = m_layer.devicePixelRatio();
  // Where each footfall is, for all three at once (one look at each epoch).
  std::array<std::vector<QPointF>, kEstimatorCount> at;
  for (std::size_t k = from; k < to; ++k) {
    const app::StanceRec& s = st[k];
    if (s.last >= m_state.epochs) break;
    const std::size_t mid = (static_cast<std::size_t>(s.first) + s.last) / 2;
    const app::EpochRec& rec = m_state.run->epochs[mid];
    for (std::size_t e = 0; e < kEstimatorCount; ++e) at[e].push_back(t.map(worldPos(rec.est[e])));
  }
  m_trackRaster.begin(&m_layer);
  for (std::size_t e = 0; e < kEstimatorCount; ++e) {
    if (!m_visible[e]) continue;
    QColor c = theme::estimatorColor(e);
    const QColor pen = c.darker(130);
    c.setAlpha(170);
    const double r = e == 2 ? 3.2 : 2.4;
    PixelSets& drawn = m_layerDrawn[e];
    for (const QPointF& s : at[e]) {
      const int x = pixelOf(s.x()), y = pixelOf(s.y());
      if (!drawn.insertDot(x, y, pixelKey(x, y))) continue;  // a footfall on that pixel already
      // QPainter::drawEllipse(s, r, r) with QPen(pen, 1.0) and brush c, antialiased.
      m_trackRaster.disc(s * dpr, r * dpr, c, pen, 1.0 * dpr);
    }
  }
}

void FloorPlanView::paintMarkers(QPainter& p) const {
  if (!m_state.run || m_state.epochs == 0) return;
  const app::EpochRec& ep = m_state.run->epochs[m_state.epochAt(m_cursor)];
  for (std::size_t e = 0; e < kEstimatorCount; ++e) {
    if (!m_visible[e]) continue;
    const QPointF s = worldToScreen(worldPos(ep.est[e]));
    const QColor c = theme::estimatorColor(e);
    drawHeading(p, s, ep.est[e].rpyDeg[2], e == 2 ? 26.0 : 18.0, c.darker(140));
    p.setPen(QPen(Qt::white, 2.0));
    p.setBrush(c);
    const double r = e == 2 ? 7.0 : 5.0;
    p.drawEllipse(s, r, r);
  }
}

void FloorPlanView::paintOverlay(QPainter& p) const {
  // Scale bar, bottom right.
  const double target = 120.0 / m_scale;
  const double len = niceStep(target) > target * 1.6 ? niceStep(target) / 2 : niceStep(target);
  const double px = len * m_scale;
  const QPointF o(width() - px - 16, height() - 22);
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(255, 255, 255, 210));
  p.drawRoundedRect(QRectF(o.x() - 8, o.y() - 16, px + 16, 28), 3, 3);
  p.setPen(QPen(QColor(0x20, 0x20, 0x24), 2.0));
  p.drawLine(o, o + QPointF(px, 0));
  p.drawLine(o + QPointF(0, -4), o + QPointF(0, 4));
  p.drawLine(o + QPointF(px, -4), o + QPointF(px, 4));
  QFont f = font();
  f.setPointSizeF(f.pointSizeF() - 1);
  p.setFont(f);
  p.drawText(QRectF(o.x(), o.y() - 16, px, 12), Qt::AlignCenter,
             len >= 1 ? tr("%1 m").arg(len) : tr("%1 cm").arg(len * 100));
  // North arrow, top right.
  const QPointF n(width() - 22, 30);
  p.setPen(QPen(QColor(0x30, 0x30, 0x34), 1.5));
  p.setBrush(QColor(0x30, 0x30, 0x34));
  const QPointF arrow[3] = {n + QPointF(0, -14), n + QPointF(-6, 4), n + QPointF(6, 4)};
  p.drawPolygon(arrow, 3);
  p.drawText(QRectF(n.x() - 10, n.y() + 5, 20, 14), Qt::AlignCenter, tr("N"));
  // Mouse position.
  if (m_mouseInside) {
    p.setPen(QColor(0x50, 0x54, 0x5A));
    p.drawText(
        QPointF(8, 16),
        tr("x %1 m   y %2 m").arg(m_mouseWorld.x(), 0, 'f', 2).arg(m_mouseWorld.y(), 0, 'f', 2));
  }
  if (!m_state.run || m_state.epochs == 0) {
    p.setPen(QColor(0x90, 0x94, 0x9A));
    p.drawText(
        rect(), Qt::AlignCenter,
        m_state.walk ? tr("waiting for the first epochs…") : tr("no walk: open a file or connect"));
  }
}

// ----- Interaction -----------------------------------------------------------

void FloorPlanView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  if (m_startMode) {
    m_startDragging = true;
    m_startPress = m_startNow = screenToWorld(event->position());
    update();
    return;
  }
  m_dragging = true;
  m_dragMoved = false;
  m_dragStart = event->position().toPoint();
  m_centerAtDrag = m_center;
  setCursor(Qt::ClosedHandCursor);
}

void FloorPlanView::mouseMoveEvent(QMouseEvent* event) {
  m_mouseWorld = screenToWorld(event->position());
  m_mouseInside = true;
  if (m_startDragging) {
    m_startNow = m_mouseWorld;
  } else if (m_dragging) {
    const QPoint d = event->position().toPoint() - m_dragStart;
    if (d.manhattanLength() > 3) m_dragMoved = true;
    if (m_dragMoved) {
      m_center = m_centerAtDrag + QPointF(-d.x() / m_scale, d.y() / m_scale);
      m_userView = true;
      setFollow(false);
    }
  }
  update();
}

void FloorPlanView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  if (m_startDragging) {
    // A drag shorter than 6 px keeps the heading the start had (or east).
    m_startNow = screenToWorld(event->position());
    const QPointF d = worldToScreen(m_startNow) - worldToScreen(m_startPress);
    double yawDeg =
        m_startPose
            ? m_startPose->yawDeg
            : (m_state.run && m_state.run->map.active.load() ? m_mapSnap.start.yawDeg : 0.0);
    if (std::hypot(d.x(), d.y()) >= 6.0) {
      const QPointF w = m_startNow - m_startPress;
      yawDeg = std::atan2(w.y(), w.x()) * kRadToDeg;
    }
    m_startDragging = false;
    const QPointF at = m_startPress;
    setStartMode(false);
    emit startPoseChosen(at, yawDeg);
    return;
  }
  m_dragging = false;
  setCursor(Qt::OpenHandCursor);
  if (!m_dragMoved && (event->modifiers() & Qt::ControlModifier)) {
    emit checkpointClicked(screenToWorld(event->position()), event->modifiers());
    return;
  }
  if (m_dragMoved || !m_state.run) return;
  // A click near a track moves the time cursor to the nearest epoch there.
  double best = 12.0;
  std::size_t bestIndex = SIZE_MAX;
  for (std::size_t e = 0; e <= kEstimatorCount; ++e) {
    const bool isMap = e == kEstimatorCount;
    if (isMap ? !m_mapVisible : !m_visible[e]) continue;
    const Track& tr = isMap ? m_map : m_tracks[e];
    for (qsizetype i = 0; i < tr.world.size(); ++i) {
      const QPointF d = worldToScreen(tr.world[i]) - event->position();
      const double dist = std::hypot(d.x(), d.y());
      if (dist < best) {
        best = dist;
        bestIndex = tr.index[static_cast<std::size_t>(i)];
      }
    }
  }
  if (bestIndex != SIZE_MAX && bestIndex < m_state.epochs) {
    emit cursorRequested(m_state.run->epochs[bestIndex].t);
  }
}

void FloorPlanView::keyPressEvent(QKeyEvent* event) {
  if (m_startMode && event->key() == Qt::Key_Escape) {
    setStartMode(false);
    return;
  }
  QWidget::keyPressEvent(event);
}

void FloorPlanView::mouseDoubleClickEvent(QMouseEvent*) {
  m_userView = false;
  setFollow(false);
  fitAll();
}

void FloorPlanView::wheelEvent(QWheelEvent* event) {
  const double factor = std::pow(1.0015, event->angleDelta().y());
  const QPointF before = screenToWorld(event->position());
  m_scale = std::clamp(m_scale * factor, kMinScale, kMaxScale);
  if (!m_follow) {
    const QPointF after = screenToWorld(event->position());
    m_center += before - after;
  }
  m_userView = true;
  if (m_tolerance > 2 * kTolerancePx / m_scale || m_tolerance < 0.25 * kTolerancePx / m_scale) {
    resetTracks();
    extendTracks();
  }
  update();
}

}  // namespace footnav::ui
