// Floor-plan calibration and checkpoint editing, the model behind the floor
// plan view (issue 6, "Floor plans"). Image pixels (x right, y down) map to
// local ENU metres (x east, y north, log-format.md "Frames") by a scale from
// two clicked points and their typed distance, the origin (the pixel of local
// (0, 0)) and a rotation. The calibration lives beside the plan as
// PLAN.footnav.json (docs/export.md) and is reused when the plan is loaded
// again; it also carries the plan's anchor on the globe for geo exports.
#pragma once

#include "app/export/geo_export.hpp"
#include "nav/eval/metrics.hpp"
#include "nav/io/log_io.hpp"
#include "nav/types.hpp"

#include <QJsonObject>
#include <QPointF>
#include <QSize>
#include <QString>
#include <QTransform>
#include <QWidget>

#include <optional>
#include <vector>

class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;

namespace footnav::ui {

struct PlanCalibration {
  double metresPerPixel = 0.0;  ///< m/px; 0 = not calibrated
  QPointF originPx;             ///< image point of local (0, 0)
  /// Angle (deg, counter-clockwise) from local +x (east) to the image's +x
  /// (rightward) axis: 0 = the image's right is east and its up is north.
  double rotationDeg = 0.0;
  QSize imageSize;                       ///< of the plan it was made for (a check on reload)
  std::optional<app::GeoAnchor> anchor;  ///< the plan's origin on the globe

  [[nodiscard]] bool isCalibrated() const { return metresPerPixel > 0.0; }
  /// Image pixels -> local metres.
  [[nodiscard]] QTransform imageToLocal() const;
  /// Local metres -> image pixels.
  [[nodiscard]] QTransform localToImage() const;
  [[nodiscard]] QPointF toLocal(const QPointF& px) const { return imageToLocal().map(px); }
  [[nodiscard]] QPointF toImage(const QPointF& m) const { return localToImage().map(m); }

  /// Sets the scale from two image points `metres` apart; false (unchanged)
  /// when the points coincide or the distance is not positive.
  bool setScaleFromClicks(const QPointF& a, const QPointF& b, double metres);

  [[nodiscard]] QJsonObject toJson() const;
  /// Reads toJson()'s object; nullopt and a sentence naming the key on error.
  [[nodiscard]] static std::optional<PlanCalibration> fromJson(const QJsonObject& o,
                                                               QString* error);
  /// "plan.png" -> "plan.png.footnav.json".
  [[nodiscard]] static QString sidecarPath(const QString& planPath);
  bool save(const QString& planPath, QString* error) const;
  /// The calibration saved beside `planPath`; nullopt when there is none
  /// (error empty) or it is unreadable (error set).
  [[nodiscard]] static std::optional<PlanCalibration> load(const QString& planPath, QString* error);
};

/// The two clicks of "calibrate scale": a third click starts over.
class ScaleClicks {
 public:
  void click(const QPointF& px);
  void reset() { m_count = 0; }
  [[nodiscard]] int count() const { return m_count; }
  [[nodiscard]] bool ready() const { return m_count == 2; }
  [[nodiscard]] QPointF first() const { return m_a; }
  [[nodiscard]] QPointF second() const { return m_b; }
  [[nodiscard]] double pixels() const;
  /// m/px for the typed distance, once two distinct points are in.
  [[nodiscard]] std::optional<double> metresPerPixel(double metres) const;

 private:
  QPointF m_a, m_b;
  int m_count = 0;
};

/// Checkpoints being edited on the plan (log-format.md section 3).
class CheckpointEditor {
 public:
  [[nodiscard]] const std::vector<Checkpoint>& checkpoints() const { return m_cps; }
  void setCheckpoints(std::vector<Checkpoint> cps);
  /// Appends a checkpoint at a local point (metres); returns its index.
  std::size_t add(const QPointF& local, const QString& label = {});
  /// Inserts before `index` (clamped to the end).
  std::size_t insert(std::size_t index, const QPointF& local, const QString& label = {});
  bool move(std::size_t index, const QPointF& local);
  bool remove(std::size_t index);
  bool setLabel(std::size_t index, const QString& label);
  /// The checkpoint nearest `local` within `radiusM`, or -1.
  [[nodiscard]] int hit(const QPointF& local, double radiusM) const;
  [[nodiscard]] bool isModified() const { return m_modified; }
  /// "CP1", "CP2", ...: the first such label no checkpoint has yet.
  [[nodiscard]] QString nextLabel() const;

  bool load(const QString& path, QString* error);
  /// Writes log-format.md section 3 via io::writeCheckpoints (atomically).
  bool save(const QString& path, QString* error);

  /// Each checkpoint's distance (m) to the nearest point of the track.
  [[nodiscard]] std::vector<double> distancesToTrack(
      const std::vector<eval::TrackPoint>& track) const;

 private:
  std::vector<Checkpoint> m_cps;
  bool m_modified = false;
};

/// A small window that shows a plan and takes the two clicks of "calibrate
/// scale" and their real distance (a spin box, no modal input dialog); the
/// origin by a right click or typed in pixels; the rotation typed; and the
/// plan's anchor on the globe (latitude, longitude, heading, height).
class PlanCalibrationDialog : public QWidget {
  Q_OBJECT

 public:
  explicit PlanCalibrationDialog(const QImage& plan, const PlanCalibration& start = {},
                                 QWidget* parent = nullptr);
  [[nodiscard]] const PlanCalibration& calibration() const { return m_cal; }
  [[nodiscard]] const ScaleClicks& clicks() const { return m_clicks; }
  /// Image point under a widget position of the picture (for tests and the view).
  [[nodiscard]] QPointF imagePoint(const QPoint& widgetPos) const;
  [[nodiscard]] QPoint widgetPoint(const QPointF& imagePos) const;
  [[nodiscard]] QWidget* picture() const { return m_picture; }

 signals:
  void calibrated(const footnav::ui::PlanCalibration& cal);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void updateState();
  void applyScale();
  void paintPicture(QPainter& p) const;
  void takeOrigin();
  void takeAnchor();
  void showAnchorHint();
  void showOrigin();
  /// The plan at 1:1 where the screen allows (85 % of it at most).
  [[nodiscard]] QSize initialSize() const;

  QImage m_plan;
  PlanCalibration m_cal;
  ScaleClicks m_clicks;
  QWidget* m_picture = nullptr;
  QDoubleSpinBox* m_distance = nullptr;
  QDoubleSpinBox* m_rotation = nullptr;
  QDoubleSpinBox* m_originX = nullptr;
  QDoubleSpinBox* m_originY = nullptr;
  QGroupBox* m_anchorBox = nullptr;
  QDoubleSpinBox* m_latitude = nullptr;
  QDoubleSpinBox* m_longitude = nullptr;
  QDoubleSpinBox* m_heading = nullptr;
  QDoubleSpinBox* m_altitude = nullptr;
  QLabel* m_anchorHint = nullptr;
  QLabel* m_status = nullptr;
  QPushButton* m_apply = nullptr;
};

}  // namespace footnav::ui
