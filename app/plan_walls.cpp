#include "app/plan_walls.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>
#include <vector>

namespace footnav::app {

std::optional<map::PlanFrame> readPlanFrame(const QString& planPath, QString* error) {
  const QString path = planPath + QStringLiteral(".footnav.json");
  auto fail = [&](const QString& why) -> std::optional<map::PlanFrame> {
    if (error) *error = path + QStringLiteral(": ") + why;
    return std::nullopt;
  };
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    return fail(
        QStringLiteral("cannot read the plan calibration (calibrate the plan in the "
                       "window first)"));
  QJsonParseError perr{};
  const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &perr);
  if (perr.error != QJsonParseError::NoError || !doc.isObject())
    return fail(QStringLiteral("not a JSON object (%1)").arg(perr.errorString()));
  const QJsonObject o = doc.object();
  if (o.value("format").toString() != QLatin1String("footnav-plan-calibration/1"))
    return fail(QStringLiteral("'format' must be \"footnav-plan-calibration/1\""));
  map::PlanFrame fr;
  fr.metresPerPixel = o.value("metres_per_pixel").toDouble(0.0);
  if (!(fr.metresPerPixel > 0.0) || !std::isfinite(fr.metresPerPixel))
    return fail(
        QStringLiteral("'metres_per_pixel' must be a positive number (the plan is not "
                       "calibrated)"));
  const QJsonArray origin = o.value("origin_px").toArray();
  if (origin.size() != 2 || !origin[0].isDouble() || !origin[1].isDouble())
    return fail(QStringLiteral("'origin_px' must be two numbers [x, y]"));
  fr.originU = origin[0].toDouble();
  fr.originV = origin[1].toDouble();
  const QJsonValue rot = o.value("rotation_deg");
  if (!rot.isUndefined() && (!rot.isDouble() || !std::isfinite(rot.toDouble())))
    return fail(QStringLiteral("'rotation_deg' must be a number"));
  fr.rotationDeg = rot.toDouble(0.0);
  return fr;
}

std::optional<GeoAnchor> readPlanAnchor(const QString& planPath, QString* error) {
  QFile f(planPath + QStringLiteral(".footnav.json"));
  if (!f.open(QIODevice::ReadOnly)) return std::nullopt;
  const QJsonObject a = QJsonDocument::fromJson(f.readAll()).object().value("anchor").toObject();
  if (a.isEmpty()) return std::nullopt;
  const QJsonValue lat = a.value("latitude_deg"), lon = a.value("longitude_deg");
  if (!lat.isDouble() || !lon.isDouble() || std::abs(lat.toDouble()) > 90.0 ||
      std::abs(lon.toDouble()) > 180.0) {
    if (error)
      *error = f.fileName() + QStringLiteral(
                                  ": 'anchor' needs latitude_deg (-90..90) and "
                                  "longitude_deg (-180..180)");
    return std::nullopt;
  }
  GeoAnchor g;
  g.latitudeDeg = lat.toDouble();
  g.longitudeDeg = lon.toDouble();
  g.headingDeg = a.value("heading_deg").toDouble(0.0);
  g.altitudeM = a.value("altitude_m").toDouble(0.0);
  return g;
}

QTransform planToLocal(const map::PlanFrame& frame) {
  const map::Vec2 o = frame.toLocal(map::Vec2(0, 0));
  const map::Vec2 u = frame.toLocal(map::Vec2(1, 0)) - o;
  const map::Vec2 v = frame.toLocal(map::Vec2(0, 1)) - o;
  return {u.x(), u.y(), v.x(), v.y(), o.x(), o.y()};
}

std::shared_ptr<map::WallGrid> wallsFromImage(const QImage& plan, const map::PlanFrame& frame,
                                              int threshold) {
  // Transparent pixels count as white paper.
  QImage flat(plan.size(), QImage::Format_RGB32);
  flat.fill(Qt::white);
  {
    QImage src = plan.convertToFormat(QImage::Format_ARGB32_Premultiplied);
    for (int y = 0; y < src.height(); ++y) {
      const auto* in = reinterpret_cast<const QRgb*>(src.constScanLine(y));
      auto* out = reinterpret_cast<QRgb*>(flat.scanLine(y));
      for (int x = 0; x < src.width(); ++x) {
        const int a = qAlpha(in[x]);
        out[x] = qRgb(qRed(in[x]) + 255 - a, qGreen(in[x]) + 255 - a, qBlue(in[x]) + 255 - a);
      }
    }
  }
  const QImage grey = flat.convertToFormat(QImage::Format_Grayscale8);
  const auto w = static_cast<std::size_t>(grey.width());
  std::vector<std::uint8_t> levels(w * static_cast<std::size_t>(grey.height()));
  for (int y = 0; y < grey.height(); ++y) {
    const uchar* row = grey.constScanLine(y);
    std::copy(row, row + w,
              levels.begin() + static_cast<std::ptrdiff_t>(y) * static_cast<std::ptrdiff_t>(w));
  }
  return std::make_shared<map::WallGrid>(
      map::WallGrid::fromGrey(grey.width(), grey.height(), levels, threshold, frame));
}

std::shared_ptr<map::WallGrid> loadPlanWalls(const QString& planPath, int threshold,
                                             QString* error) {
  const auto frame = readPlanFrame(planPath, error);
  if (!frame) return nullptr;
  QImage img(planPath);
  if (img.isNull()) {
    if (error) *error = planPath + QStringLiteral(": cannot read the plan image");
    return nullptr;
  }
  return wallsFromImage(img, *frame, threshold);
}

QImage planImage(const map::PlanImage& img) {
  QImage q(img.width, img.height, QImage::Format_Grayscale8);
  for (int y = 0; y < img.height; ++y) {
    std::copy_n(img.grey.begin() + static_cast<std::ptrdiff_t>(y) * img.width, img.width,
                q.scanLine(y));
  }
  return q;
}

bool writePlan(const map::PlanImage& img, const QString& pngPath, QString* error) {
  if (!planImage(img).save(pngPath, "PNG")) {
    if (error) *error = pngPath + QStringLiteral(": cannot write the plan image");
    return false;
  }
  QJsonObject o;
  o["format"] = QStringLiteral("footnav-plan-calibration/1");
  o["metres_per_pixel"] = img.frame.metresPerPixel;
  o["origin_px"] = QJsonArray{img.frame.originU, img.frame.originV};
  o["rotation_deg"] = img.frame.rotationDeg;
  o["image_size"] = QJsonArray{img.width, img.height};
  QSaveFile f(pngPath + QStringLiteral(".footnav.json"));
  if (!f.open(QIODevice::WriteOnly) ||
      f.write(QJsonDocument(o).toJson(QJsonDocument::Indented)) < 0 || !f.commit()) {
    if (error) *error = f.fileName() + QStringLiteral(": cannot write the plan calibration");
    return false;
  }
  return true;
}

}  // namespace footnav::app
