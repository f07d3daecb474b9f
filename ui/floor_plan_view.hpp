// Dock 4's canvas: the floor plan. INS, KF and OEKF tracks in their colours
// (each toggleable), footfalls at each stance, the position and heading at
// the cursor, truth and checkpoints, a metre grid and scale bar, pan (drag),
// zoom (wheel), follow mode, and a floor-plan image under it all.
// Tracks are kept decimated in world coordinates (appended incrementally) and
// painted through one world-to-screen transform, so panning and following
// cost a repaint, not a rebuild.
#pragma once

#include "app/map_track.hpp"
#include "nav/map/wall_grid.hpp"
#include "ui/panel.hpp"
#include "ui/pixel_sets.hpp"
#include "ui/track_raster.hpp"

#include <QPixmap>
#include <QPolygonF>
#include <QSvgRenderer>

#include <array>
#include <memory>
#include <optional>
#include <unordered_set>
#include <vector>

namespace footnav::ui {

class FloorPlanView : public QWidget {
  Q_OBJECT
 public:
  explicit FloorPlanView(QWidget* parent = nullptr);

  /// New frame (data may have grown).
  void setState(const ViewState& state);
  void setCursorTime(double t);
  void setTrackVisible(std::size_t estimator, bool visible);
  void setTruthVisible(bool visible);
  void setFootfallsVisible(bool visible);
  void setImageVisible(bool visible);
  void setFollow(bool follow);
  /// Floor-plan image (SVG or raster) spanning `world` (metres, ENU; y up).
  bool setPlanImage(const QString& path, const QRectF& world);
  void clearPlanImage();
  /// Places the plan image by a calibration: image pixels (SVG: its default
  /// size in units) -> world metres (PlanCalibration::imageToLocal).
  bool setPlanImage(const QString& path, const QTransform& imageToWorld);
  /// Faint "before" tracks of a previous run (one polyline per estimator,
  /// empty to clear), drawn under the current tracks until dismissed.
  void setBeforeTracks(const std::array<QPolygonF, kEstimatorCount>& tracks);
  [[nodiscard]] bool hasBeforeTracks() const;
  [[nodiscard]] int beforeTrackPoints(std::size_t estimator) const;
  /// Checkpoints drawn instead of the walk's (being edited), each with its
  /// distance to the OEKF track (m; NaN or missing: unknown).
  void setEditedCheckpoints(const std::vector<Checkpoint>& cps, const std::vector<double>& dist);
  /// A walk starts: the layer's drawing buffers are made now (while the worker
  /// reads it), not in the first paint of its tracks.
  void prepareForWalk();
  /// Fits tracks, truth, checkpoints (and the plan image) into view.
  void fitAll();

  // ----- The map estimator (issue 14) -------------------------------------
  /// The plan as an image already in memory (the demo's generated office).
  bool setPlanImage(const QImage& image, const QTransform& imageToWorld);
  void setMapVisible(bool visible);
  [[nodiscard]] bool mapVisible() const { return m_mapVisible; }
  /// The walls the map estimator uses, drawn over the plan (null: none).
  void setWalls(std::shared_ptr<const map::WallGrid> walls);
  void setWallsVisible(bool visible);
  [[nodiscard]] bool wallsVisible() const { return m_wallsVisible; }
  /// The start pose to draw (the chosen one; none: the one the run used).
  void setStartPose(std::optional<map::MapStart> start);
  /// "Set start": press where the walk starts, drag the walking direction,
  /// release; startPoseChosen then, and the mode ends. Escape cancels.
  void setStartMode(bool on);
  [[nodiscard]] bool startMode() const { return m_startMode; }
  /// Points of the decimated map track (tests).
  [[nodiscard]] int mapTrackPoints() const { return static_cast<int>(m_map.world.size()); }
  /// Whether the map track shown is the smoothed (forward-backward) one.
  [[nodiscard]] bool mapSmoothed() const { return m_mapSmoothed; }
  /// The map record at the cursor (nullopt without a map track).
  [[nodiscard]] std::optional<app::MapRec> mapAtCursor() const;
  [[nodiscard]] const app::MapSnapshot& mapSnapshot() const { return m_mapSnap; }

  [[nodiscard]] bool follow() const { return m_follow; }
  [[nodiscard]] double scale() const { return m_scale; }
  [[nodiscard]] QPointF center() const { return m_center; }
  /// Points of an estimator's decimated track (tests).
  [[nodiscard]] int trackPoints(std::size_t estimator) const;
  /// Where the marker of `estimator` is drawn (world, m).
  [[nodiscard]] QPointF markerPosition(std::size_t estimator) const;
  [[nodiscard]] QPointF worldToScreen(QPointF w) const;
  [[nodiscard]] QPointF screenToWorld(QPointF s) const;

 signals:
  void followChanged(bool follow);
  void cursorRequested(double t);
  /// A click with Ctrl (add) or Ctrl+Shift (remove) on the plan, in world metres.
  void checkpointClicked(QPointF world, Qt::KeyboardModifiers modifiers);
  /// "Set start" finished: where the walk starts (world m) and its direction (deg CCW from east).
  void startPoseChosen(QPointF world, double yawDeg);
  void startModeChanged(bool on);

 protected:
  void paintEvent(QPaintEvent* event) override;
  /// QEvent::LanguageChange: the tooltip again (the texts it paints are made
  /// at each paint, and Qt repaints after a language change).
  void changeEvent(QEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void retranslateUi();
  /// Decimated positions (m), kept as the float pairs the epochs hold (half
  /// the memory of QPointF; every fresh page costs a fault to fill).
  class TrackPoints {
   public:
    [[nodiscard]] qsizetype size() const { return static_cast<qsizetype>(m_xy.size() / 2); }
    [[nodiscard]] bool isEmpty() const { return m_xy.empty(); }
    [[nodiscard]] QPointF operator[](qsizetype i) const {
      const auto k = static_cast<std::size_t>(2 * i);
      return {m_xy[k], m_xy[k + 1]};
    }
    [[nodiscard]] QPointF last() const { return (*this)[size() - 1]; }
    void append(float x, float y) {
      m_xy.push_back(x);
      m_xy.push_back(y);
    }
    void reserve(std::size_t points) { m_xy.reserve(2 * points); }

   private:
    std::vector<float> m_xy;
  };
  struct Track {
    TrackPoints world;                              // decimated positions (m)
    std::vector<std::uint32_t> index;               // epoch index of each point
    std::vector<qsizetype> breaks;                  // points that follow a data gap (rising)
    bool gapPending = false;                        // a gap epoch since the last point
    std::size_t consumed = 0;                       // epochs looked at
    double minX = 0, maxX = 0, minY = 0, maxY = 0;  // bounds of `world` (kept as it grows)
  };
  void resetTracks();
  void extendTracks();
  void extendMapTrack();
  /// Points [from, end) of `tr` into m_layer (TrackRaster), skipping pixel steps already there.
  void paintTrack(const Track& tr, qsizetype from, PixelSets& drawn, const QColor& color,
                  double width);
  void paintMapMarkers(QPainter& p) const;
  void paintStartPose(QPainter& p) const;
  void paintBackground(QPainter& p) const;
  void paintGrid(QPainter& p) const;
  void paintPlanImage(QPainter& p) const;
  void paintReference(QPainter& p) const;
  void paintTruth(QPainter& p) const;
  void paintCheckpoints(QPainter& p) const;
  /// Draws points [from, end) of each visible track into m_layer (TrackRaster).
  void paintTracks(const std::array<qsizetype, kEstimatorCount>& from);
  void paintFootfalls(std::size_t from, std::size_t to);
  /// Brings the cached layer (everything but the markers) up to date:
  /// rebuilt when the view changes, extended when the walk grows.
  void updateLayer();
  void paintMarkers(QPainter& p) const;
  void paintOverlay(QPainter& p) const;
  [[nodiscard]] QTransform transform() const;
  [[nodiscard]] QRectF dataBounds();
  void followCursor();

  ViewState m_state;
  std::array<Track, kEstimatorCount> m_tracks;
  const void* m_run = nullptr;
  double m_tolerance = 0.01;  // m between kept points
  std::array<bool, kEstimatorCount> m_visible{true, true, true};
  bool m_truthVisible = true, m_footfalls = true, m_imageVisible = true;
  bool m_follow = false;
  bool m_userView = false;  // the user panned or zoomed: stop auto-fitting
  double m_cursor = 0.0;
  QPointF m_center{0, 0};
  double m_scale = 60.0;  // px per metre
  std::unique_ptr<QSvgRenderer> m_svg;
  QImage m_raster;
  QRectF m_imageWorld;
  std::optional<QTransform> m_imageToWorld;  // calibrated plan (else m_imageWorld)
  std::array<QPolygonF, kEstimatorCount> m_before;
  // The map estimator (issue 14).
  Track m_map;
  std::size_t m_mapCount = 0;  // map records this frame (read once, acquire)
  bool m_mapSmoothed = false;  // m_map holds the smoothed track
  bool m_mapVisible = true;
  app::MapSnapshot m_mapSnap;
  std::shared_ptr<const map::WallGrid> m_walls;
  QImage m_wallImage;  // the walls as translucent cells, one pixel per cell
  QTransform m_wallToWorld;
  bool m_wallsVisible = false;
  std::optional<map::MapStart> m_startPose;
  bool m_startMode = false;
  bool m_startDragging = false;
  QPointF m_startPress;  // world
  QPointF m_startNow;    // world
  std::optional<std::vector<Checkpoint>> m_editedCps;
  std::vector<double> m_cpDistances;
  bool m_dragging = false;
  bool m_dragMoved = false;
  QPoint m_dragStart;
  QPointF m_centerAtDrag;
  QPointF m_mouseWorld;
  bool m_mouseInside = false;
  struct LayerKey {
    QPointF center;
    double scale = 0;
    QSize size;
    const void* run = nullptr;
    const void* walk = nullptr;
    std::array<bool, kEstimatorCount> visible{};
    bool truth = false, footfalls = false, image = false;
    qsizetype imageId = 0;
    bool map = false, mapSmoothed = false, walls = false;
    bool operator==(const LayerKey&) const = default;
  };
  QImage m_layer;
  LayerKey m_layerKey;
  std::array<qsizetype, kEstimatorCount> m_layerPoints{};
  std::size_t m_layerStances = 0;
  // What the layer already shows, per estimator: pixel-to-pixel segments of
  // the track and pixels holding a footfall. A walk that loops over the same
  // route for an hour passes the same pixels again and again; each is drawn
  // once (the picture is the same, the cost bounded by what is visible).
  std::array<PixelSets, kEstimatorCount> m_layerDrawn;
  qsizetype m_layerMapPoints = 0;
  PixelSets m_layerMapDrawn;
  TrackRaster m_trackRaster;  // draws the tracks into m_layer
  qsizetype m_imageId = 0;
  // Bounds of the walk's truth (fit-all runs every frame of a live walk).
  std::weak_ptr<const app::Walk> m_truthBoundsWalk;
  std::size_t m_truthBoundsCount = 0;
  QRectF m_truthBounds;
};

}  // namespace footnav::ui
