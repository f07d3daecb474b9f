#include "ui/plan_calibration.hpp"

#include "nav/eval/metrics.hpp"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGridLayout>
#include <QGroupBox>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QSaveFile>
#include <QScreen>
#include <QShortcut>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

namespace footnav::ui {
namespace {

constexpr const char* kFormat = "footnav-plan-calibration/1";

QJsonArray pair(double a, double b) { return QJsonArray{a, b}; }

bool readPair(const QJsonValue& v, double& a, double& b) {
  const QJsonArray arr = v.toArray();
  if (arr.size() != 2 || !arr[0].isDouble() || !arr[1].isDouble()) return false;
  a = arr[0].toDouble();
  b = arr[1].toDouble();
  return std::isfinite(a) && std::isfinite(b);
}

}  // namespace

// local = R(rotation) * s * (u - u0, -(v - v0)): the image's y runs down,
// north runs up. QTransform maps x' = m11 x + m21 y + dx, y' = m12 x + m22 y + dy.
QTransform PlanCalibration::imageToLocal() const {
  const double s = metresPerPixel;
  const double r = rotationDeg * kDegToRad;
  const double c = std::cos(r), sn = std::sin(r);
  const double u0 = originPx.x(), v0 = originPx.y();
  return QTransform(c * s, sn * s, sn * s, -c * s, -c * s * u0 - sn * s * v0,
                    -sn * s * u0 + c * s * v0);
}

QTransform PlanCalibration::localToImage() const {
  bool invertible = false;
  const QTransform inv = imageToLocal().inverted(&invertible);
  return invertible ? inv : QTransform();
}

bool PlanCalibration::setScaleFromClicks(const QPointF& a, const QPointF& b, double metres) {
  const double px = std::hypot(b.x() - a.x(), b.y() - a.y());
  if (!(px > 1e-9) || !(metres > 0.0) || !std::isfinite(metres)) return false;
  metresPerPixel = metres / px;
  return true;
}

QJsonObject PlanCalibration::toJson() const {
  QJsonObject o{{"format", kFormat},
                {"metres_per_pixel", metresPerPixel},
                {"origin_px", pair(originPx.x(), originPx.y())},
                {"rotation_deg", rotationDeg}};
  if (imageSize.isValid()) o["image_size"] = pair(imageSize.width(), imageSize.height());
  if (anchor) {
    o["anchor"] = QJsonObject{{"latitude_deg", anchor->latitudeDeg},
                              {"longitude_deg", anchor->longitudeDeg},
                              {"heading_deg", anchor->headingDeg},
                              {"altitude_m", anchor->altitudeM}};
  }
  return o;
}

std::optional<PlanCalibration> PlanCalibration::fromJson(const QJsonObject& o, QString* error) {
  auto fail = [&](const QString& msg) -> std::optional<PlanCalibration> {
    if (error) *error = msg;
    return std::nullopt;
  };
  static const QStringList known = {"format",       "metres_per_pixel", "origin_px",
                                    "rotation_deg", "image_size",       "anchor"};
  for (auto it = o.begin(); it != o.end(); ++it) {
    if (!known.contains(it.key()))
      return fail(
          PlanCalibrationDialog::tr("unknown key '%1' in the plan calibration").arg(it.key()));
  }
  if (o.value("format").toString() != QLatin1String(kFormat))
    return fail(PlanCalibrationDialog::tr("'format' must be \"%1\"").arg(QLatin1String(kFormat)));
  PlanCalibration c;
  const QJsonValue mpp = o.value("metres_per_pixel");
  if (!mpp.isDouble() || !(mpp.toDouble() >= 0.0) || !std::isfinite(mpp.toDouble()))
    return fail(PlanCalibrationDialog::tr("'metres_per_pixel' must be a number of at least 0"));
  c.metresPerPixel = mpp.toDouble();
  double x = 0, y = 0;
  if (!readPair(o.value("origin_px"), x, y))
    return fail(PlanCalibrationDialog::tr("'origin_px' must be two numbers [x, y]"));
  c.originPx = {x, y};
  const QJsonValue rot = o.value("rotation_deg");
  if (!rot.isUndefined() && (!rot.isDouble() || !std::isfinite(rot.toDouble())))
    return fail(PlanCalibrationDialog::tr("'rotation_deg' must be a number"));
  c.rotationDeg = rot.toDouble(0.0);
  if (o.contains("image_size")) {
    if (!readPair(o.value("image_size"), x, y) || x < 0 || y < 0)
      return fail(PlanCalibrationDialog::tr("'image_size' must be two numbers [width, height]"));
    c.imageSize = QSize(static_cast<int>(x), static_cast<int>(y));
  }
  if (o.contains("anchor")) {
    const QJsonObject a = o.value("anchor").toObject();
    static const QStringList anchorKeys = {"latitude_deg", "longitude_deg", "heading_deg",
                                           "altitude_m"};
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!anchorKeys.contains(it.key()))
        return fail(PlanCalibrationDialog::tr("unknown key 'anchor.%1' in the plan calibration")
                        .arg(it.key()));
    }
    app::GeoAnchor g;
    g.latitudeDeg = a.value("latitude_deg").toDouble(kNaN);
    g.longitudeDeg = a.value("longitude_deg").toDouble(kNaN);
    g.headingDeg = a.value("heading_deg").toDouble(0.0);
    g.altitudeM = a.value("altitude_m").toDouble(0.0);
    if (!(std::abs(g.latitudeDeg) <= 90.0) || !(std::abs(g.longitudeDeg) <= 180.0))
      return fail(PlanCalibrationDialog::tr(
          "'anchor' needs latitude_deg in [-90, 90] and longitude_deg in [-180, 180]"));
    c.anchor = g;
  }
  return c;
}

QString PlanCalibration::sidecarPath(const QString& planPath) {
  return planPath + QStringLiteral(".footnav.json");
}

bool PlanCalibration::save(const QString& planPath, QString* error) const {
  const QString path = sidecarPath(planPath);
  QSaveFile f(path);
  const QByteArray bytes = QJsonDocument(toJson()).toJson(QJsonDocument::Indented);
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
    if (error)
      *error = PlanCalibrationDialog::tr("Could not save the calibration to %1: %2")
                   .arg(path, f.errorString());
    return false;
  }
  return true;
}

std::optional<PlanCalibration> PlanCalibration::load(const QString& planPath, QString* error) {
  if (error) error->clear();
  const QString path = sidecarPath(planPath);
  QFile f(path);
  if (!f.exists()) return std::nullopt;
  if (!f.open(QIODevice::ReadOnly)) {
    if (error)
      *error = PlanCalibrationDialog::tr("%1: cannot read (%2)").arg(path, f.errorString());
    return std::nullopt;
  }
  QJsonParseError perr;
  const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &perr);
  if (perr.error != QJsonParseError::NoError || !doc.isObject()) {
    if (error)
      *error =
          PlanCalibrationDialog::tr("%1: not a JSON object (%2)").arg(path, perr.errorString());
    return std::nullopt;
  }
  QString why;
  auto c = fromJson(doc.object(), &why);
  if (!c && error) *error = path + QStringLiteral(": ") + why;
  return c;
}

void ScaleClicks::click(const QPointF& px) {
  if (m_count >= 2) m_count = 0;
  (m_count == 0 ? m_a : m_b) = px;
  ++m_count;
}

double ScaleClicks::pixels() const {
  return ready() ? std::hypot(m_b.x() - m_a.x(), m_b.y() - m_a.y()) : 0.0;
}

std::optional<double> ScaleClicks::metresPerPixel(double metres) const {
  if (!ready() || !(pixels() > 1e-9) || !(metres > 0.0)) return std::nullopt;
  return metres / pixels();
}

void CheckpointEditor::setCheckpoints(std::vector<Checkpoint> cps) {
  m_cps = std::move(cps);
  m_modified = false;
}

std::size_t CheckpointEditor::add(const QPointF& local, const QString& label) {
  return insert(m_cps.size(), local, label);
}

std::size_t CheckpointEditor::insert(std::size_t index, const QPointF& local,
                                     const QString& label) {
  index = std::min(index, m_cps.size());
  m_cps.insert(m_cps.begin() + static_cast<std::ptrdiff_t>(index),
               Checkpoint{local.x(), local.y(), label.toStdString()});
  m_modified = true;
  return index;
}

bool CheckpointEditor::move(std::size_t index, const QPointF& local) {
  if (index >= m_cps.size()) return false;
  m_cps[index].x = local.x();
  m_cps[index].y = local.y();
  m_modified = true;
  return true;
}

bool CheckpointEditor::remove(std::size_t index) {
  if (index >= m_cps.size()) return false;
  m_cps.erase(m_cps.begin() + static_cast<std::ptrdiff_t>(index));
  m_modified = true;
  return true;
}

bool CheckpointEditor::setLabel(std::size_t index, const QString& label) {
  if (index >= m_cps.size()) return false;
  // A comma would split the CSV cell (log-format.md section 3 has no quoting).
  QString clean = label;
  clean.replace(QLatin1Char(','), QLatin1Char(' ')).replace(QLatin1Char('\n'), QLatin1Char(' '));
  m_cps[index].label = clean.toStdString();
  m_modified = true;
  return true;
}

QString CheckpointEditor::nextLabel() const {
  for (std::size_t n = 1;; ++n) {
    const std::string label = "CP" + std::to_string(n);
    if (std::none_of(m_cps.begin(), m_cps.end(),
                     [&](const Checkpoint& c) { return c.label == label; }))
      return QString::fromStdString(label);
  }
}

int CheckpointEditor::hit(const QPointF& local, double radiusM) const {
  int best = -1;
  double bestD = radiusM;
  for (std::size_t i = 0; i < m_cps.size(); ++i) {
    const double d = std::hypot(m_cps[i].x - local.x(), m_cps[i].y - local.y());
    if (d <= bestD) {
      bestD = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

bool CheckpointEditor::load(const QString& path, QString* error) {
  try {
    setCheckpoints(io::readCheckpoints(path.toStdString()));
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
}

bool CheckpointEditor::save(const QString& path, QString* error) {
  for (auto& c : m_cps) {  // labels typed elsewhere: keep the CSV cell intact
    std::replace(c.label.begin(), c.label.end(), ',', ' ');
  }
  std::ostringstream os;
  io::writeCheckpoints(os, m_cps);
  const QByteArray bytes = QByteArray::fromStdString(os.str());
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
    if (error)
      *error = PlanCalibrationDialog::tr("Could not save the checkpoints to %1: %2")
                   .arg(path, f.errorString());
    return false;
  }
  m_modified = false;
  return true;
}

std::vector<double> CheckpointEditor::distancesToTrack(
    const std::vector<eval::TrackPoint>& track) const {
  if (track.empty()) return std::vector<double>(m_cps.size(), kNaN);
  return eval::errorsAgainstCheckpoints(track, m_cps).nearest;
}

// --- PlanCalibrationDialog --------------------------------------------------

PlanCalibrationDialog::PlanCalibrationDialog(const QImage& plan, const PlanCalibration& start,
                                             QWidget* parent)
    : QWidget(parent), m_plan(plan), m_cal(start) {
  setWindowTitle(PlanCalibrationDialog::tr("Calibrate floor plan"));
  m_cal.imageSize = plan.size();
  auto* layout = new QVBoxLayout(this);
  auto* help = new QLabel(
      PlanCalibrationDialog::tr(
          "Click two points whose real distance you know, type the distance and press Apply "
          "scale. Right-click to put the origin (local 0, 0)."),
      this);
  help->setWordWrap(true);
  layout->addWidget(help);
  m_picture = new QWidget(this);
  m_picture->setObjectName(QStringLiteral("picture"));
  m_picture->setMinimumSize(320, 240);
  m_picture->installEventFilter(this);
  layout->addWidget(m_picture, 1);
  auto* grid = new QGridLayout;
  m_distance = new QDoubleSpinBox(this);
  m_distance->setObjectName(QStringLiteral("distance"));
  m_distance->setRange(0.001, 100000.0);
  m_distance->setDecimals(3);
  m_distance->setValue(1.0);
  m_distance->setSuffix(PlanCalibrationDialog::tr(" m"));
  m_rotation = new QDoubleSpinBox(this);
  m_rotation->setObjectName(QStringLiteral("rotation"));
  m_rotation->setRange(-360.0, 360.0);
  m_rotation->setDecimals(2);
  m_rotation->setSuffix(PlanCalibrationDialog::tr(" deg"));
  m_rotation->setValue(m_cal.rotationDeg);
  m_apply = new QPushButton(PlanCalibrationDialog::tr("Apply scale"), this);
  m_apply->setObjectName(QStringLiteral("applyScale"));
  m_status = new QLabel(this);
  m_status->setObjectName(QStringLiteral("status"));
  grid->addWidget(new QLabel(PlanCalibrationDialog::tr("Distance between the two points:"), this),
                  0, 0);
  grid->addWidget(m_distance, 0, 1);
  grid->addWidget(m_apply, 0, 2);
  grid->addWidget(
      new QLabel(PlanCalibrationDialog::tr("Rotation of the image's x axis from east:"), this), 1,
      0);
  grid->addWidget(m_rotation, 1, 1);
  auto pixelBox = [this](const QString& name, double max) {
    auto* b = new QDoubleSpinBox(this);
    b->setObjectName(name);
    b->setRange(-max, max);
    b->setDecimals(1);
    b->setSuffix(PlanCalibrationDialog::tr(" px"));
    return b;
  };
  const double extent = std::max(plan.width(), plan.height()) * 4.0 + 1000.0;
  m_originX = pixelBox(QStringLiteral("originX"), extent);
  m_originY = pixelBox(QStringLiteral("originY"), extent);
  auto* originRow = new QHBoxLayout;
  originRow->addWidget(m_originX);
  originRow->addWidget(m_originY);
  grid->addWidget(new QLabel(PlanCalibrationDialog::tr("Origin (local 0, 0) in the image:"), this),
                  2, 0);
  grid->addLayout(originRow, 2, 1, 1, 2);
  layout->addLayout(grid);

  m_anchorBox =
      new QGroupBox(PlanCalibrationDialog::tr("Anchor on the globe (for GeoJSON, GPX, KML)"), this);
  m_anchorBox->setObjectName(QStringLiteral("anchor"));
  m_anchorBox->setCheckable(true);
  m_anchorBox->setChecked(m_cal.anchor.has_value());
  auto* ag = new QGridLayout(m_anchorBox);
  auto geoBox = [this](const QString& name, double lo, double hi, int decimals,
                       const QString& suffix) {
    auto* b = new QDoubleSpinBox(this);
    b->setObjectName(name);
    b->setRange(lo, hi);
    b->setDecimals(decimals);
    b->setSuffix(suffix);
    return b;
  };
  m_latitude =
      geoBox(QStringLiteral("latitude"), -90.0, 90.0, 7, PlanCalibrationDialog::tr(" ° N"));
  m_longitude =
      geoBox(QStringLiteral("longitude"), -180.0, 180.0, 7, PlanCalibrationDialog::tr(" ° E"));
  m_heading = geoBox(QStringLiteral("heading"), -360.0, 360.0, 2, PlanCalibrationDialog::tr(" °"));
  m_altitude =
      geoBox(QStringLiteral("altitude"), -1000.0, 10000.0, 2, PlanCalibrationDialog::tr(" m"));
  const app::GeoAnchor a = m_cal.anchor.value_or(app::GeoAnchor{});
  m_latitude->setValue(a.latitudeDeg);
  m_longitude->setValue(a.longitudeDeg);
  m_heading->setValue(a.headingDeg);
  m_altitude->setValue(a.altitudeM);
  m_heading->setToolTip(PlanCalibrationDialog::tr(
      "Direction of the plan's local +y axis, degrees clockwise from true north."));
  ag->addWidget(new QLabel(PlanCalibrationDialog::tr("Latitude of the origin:"), this), 0, 0);
  ag->addWidget(m_latitude, 0, 1);
  ag->addWidget(new QLabel(PlanCalibrationDialog::tr("Longitude of the origin:"), this), 0, 2);
  ag->addWidget(m_longitude, 0, 3);
  ag->addWidget(new QLabel(PlanCalibrationDialog::tr("Heading of +y from true north:"), this), 1,
                0);
  ag->addWidget(m_heading, 1, 1);
  ag->addWidget(new QLabel(PlanCalibrationDialog::tr("Ellipsoidal height:"), this), 1, 2);
  ag->addWidget(m_altitude, 1, 3);
  layout->addWidget(m_anchorBox);
  showOrigin();
  for (QDoubleSpinBox* b : {m_originX, m_originY}) {
    connect(b, &QDoubleSpinBox::valueChanged, this, &PlanCalibrationDialog::takeOrigin);
  }
  for (QDoubleSpinBox* b : {m_latitude, m_longitude, m_heading, m_altitude}) {
    connect(b, &QDoubleSpinBox::valueChanged, this, &PlanCalibrationDialog::takeAnchor);
  }
  connect(m_anchorBox, &QGroupBox::toggled, this, &PlanCalibrationDialog::takeAnchor);

  m_anchorHint = new QLabel(m_anchorBox);
  m_anchorHint->setObjectName(QStringLiteral("anchorHint"));
  m_anchorHint->setWordWrap(true);
  ag->addWidget(m_anchorHint, 2, 0, 1, 4);
  layout->addWidget(m_status);
  // Issue 15: a Close button and Escape (every change is already saved).
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  buttons->setObjectName(QStringLiteral("buttons"));
  connect(buttons, &QDialogButtonBox::rejected, this, &QWidget::close);
  layout->addWidget(buttons);
  auto* escape = new QShortcut(QKeySequence(Qt::Key_Escape), this);
  escape->setContext(Qt::WindowShortcut);
  connect(escape, &QShortcut::activated, this, &QWidget::close);
  resize(initialSize());
  connect(m_apply, &QPushButton::clicked, this, &PlanCalibrationDialog::applyScale);
  connect(m_rotation, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    m_cal.rotationDeg = v;
    updateState();
    emit calibrated(m_cal);
  });
  showAnchorHint();
  updateState();
}

namespace {
/// Scale and offset that fit the image into the picture widget, centred.
QTransform fitTransform(const QSize& image, const QSize& widget) {
  if (image.isEmpty() || widget.isEmpty()) return {};
  const double s = std::min(static_cast<double>(widget.width()) / image.width(),
                            static_cast<double>(widget.height()) / image.height());
  const double dx = (widget.width() - s * image.width()) / 2.0;
  const double dy = (widget.height() - s * image.height()) / 2.0;
  return QTransform(s, 0, 0, s, dx, dy);
}
}  // namespace

QPointF PlanCalibrationDialog::imagePoint(const QPoint& widgetPos) const {
  return fitTransform(m_plan.size(), m_picture->size()).inverted().map(QPointF(widgetPos));
}

QPoint PlanCalibrationDialog::widgetPoint(const QPointF& imagePos) const {
  return fitTransform(m_plan.size(), m_picture->size()).map(imagePos).toPoint();
}

bool PlanCalibrationDialog::eventFilter(QObject* watched, QEvent* event) {
  if (watched != m_picture) return QWidget::eventFilter(watched, event);
  if (event->type() == QEvent::Paint) {
    QPainter p(m_picture);
    paintPicture(p);
    return true;
  }
  if (event->type() == QEvent::MouseButtonPress) {
    auto* me = static_cast<QMouseEvent*>(event);
    const QPointF px = imagePoint(me->position().toPoint());
    if (me->button() == Qt::RightButton) {
      m_cal.originPx = px;
      showOrigin();
      emit calibrated(m_cal);
    } else {
      m_clicks.click(px);
    }
    updateState();
    m_picture->update();
    return true;
  }
  return QWidget::eventFilter(watched, event);
}

void PlanCalibrationDialog::paintPicture(QPainter& p) const {
  const QTransform fit = fitTransform(m_plan.size(), m_picture->size());
  p.fillRect(m_picture->rect(), palette().base());
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.setTransform(fit);
  p.drawImage(QPointF(0, 0), m_plan);
  p.resetTransform();
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(QColor(0xD6, 0x28, 0x28), 2));
  const QPointF a = fit.map(m_clicks.first()), b = fit.map(m_clicks.second());
  if (m_clicks.count() >= 1) p.drawEllipse(a, 4, 4);
  if (m_clicks.ready()) {
    p.drawEllipse(b, 4, 4);
    p.drawLine(a, b);
  }
  const QPointF o = fit.map(m_cal.originPx);
  p.setPen(QPen(QColor(0x2F, 0x7E, 0xD8), 2));
  p.drawLine(o - QPointF(8, 0), o + QPointF(8, 0));
  p.drawLine(o - QPointF(0, 8), o + QPointF(0, 8));
}

void PlanCalibrationDialog::showOrigin() {
  const QSignalBlocker bx(m_originX), by(m_originY);
  m_originX->setValue(m_cal.originPx.x());
  m_originY->setValue(m_cal.originPx.y());
}

void PlanCalibrationDialog::takeOrigin() {
  m_cal.originPx = {m_originX->value(), m_originY->value()};
  m_picture->update();
  emit calibrated(m_cal);
}

void PlanCalibrationDialog::takeAnchor() {
  // Ticking the box is not yet a place: 0 N, 0 E stands for "not typed" and
  // is not saved as an anchor until a latitude or longitude is entered.
  const bool typed = m_latitude->value() != 0.0 || m_longitude->value() != 0.0;
  if (m_anchorBox->isChecked() && typed) {
    m_cal.anchor = app::GeoAnchor{m_latitude->value(), m_longitude->value(), m_heading->value(),
                                  m_altitude->value()};
  } else {
    m_cal.anchor.reset();
  }
  showAnchorHint();
  emit calibrated(m_cal);
}

void PlanCalibrationDialog::showAnchorHint() {
  const bool waiting = m_anchorBox->isChecked() && !m_cal.anchor;
  m_anchorHint->setVisible(waiting);
  m_anchorHint->setText(
      PlanCalibrationDialog::tr("Type the latitude and longitude of the origin: the anchor is "
                                "saved once they are set (0 N, 0 E counts as not set)."));
}

QSize PlanCalibrationDialog::initialSize() const {
  // The plan at 1:1 where the screen allows, else the largest window that
  // leaves a margin of the screen free; never smaller than the controls need.
  const QScreen* screen =
      parentWidget() != nullptr ? parentWidget()->screen() : QGuiApplication::primaryScreen();
  const QSize avail = screen != nullptr ? screen->availableGeometry().size() : QSize(1280, 800);
  const QSize controls = sizeHint();
  const QSize want(std::max(m_plan.width() + 40, controls.width()),
                   m_plan.height() + controls.height() - m_picture->minimumHeight() + 20);
  const QSize cap(avail.width() * 85 / 100, avail.height() * 85 / 100);
  return want.boundedTo(cap)
      .expandedTo(minimumSizeHint())
      .expandedTo(QSize(720, 560).boundedTo(cap));
}

void PlanCalibrationDialog::applyScale() {
  if (const auto mpp = m_clicks.metresPerPixel(m_distance->value())) {
    m_cal.metresPerPixel = *mpp;
    emit calibrated(m_cal);
  }
  updateState();
}

void PlanCalibrationDialog::updateState() {
  m_apply->setEnabled(m_clicks.ready() && m_clicks.pixels() > 0.0);
  QString text;
  if (!m_clicks.ready()) {
    text = PlanCalibrationDialog::tr("Click point %1 of 2.").arg(m_clicks.count() + 1);
  } else {
    text =
        PlanCalibrationDialog::tr("The points are %1 px apart.").arg(m_clicks.pixels(), 0, 'f', 1);
  }
  if (m_cal.isCalibrated()) {
    text += QLatin1Char(' ') + PlanCalibrationDialog::tr("Scale: %1 m/px (%2 px/m).")
                                   .arg(m_cal.metresPerPixel, 0, 'g', 6)
                                   .arg(1.0 / m_cal.metresPerPixel, 0, 'g', 6);
  }
  m_status->setText(text);
}

}  // namespace footnav::ui
