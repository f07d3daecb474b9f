#include "app/export/geo_export.hpp"

#include "nav/config_json.hpp"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QXmlStreamWriter>

#include <cmath>
#include <exception>

namespace footnav::app {
namespace {

class ExportText {
  Q_DECLARE_TR_FUNCTIONS(ExportText)
};

// WGS-84 (NIMA TR8350.2): semi-major axis and first eccentricity squared.
constexpr double kWgsA = 6378137.0;
constexpr double kWgsF = 1.0 / 298.257223563;
constexpr double kWgsE2 = kWgsF * (2.0 - kWgsF);

Vec3 geodeticToEcef(double lat, double lon, double h) {
  const double n = kWgsA / std::sqrt(1.0 - kWgsE2 * std::sin(lat) * std::sin(lat));
  return {(n + h) * std::cos(lat) * std::cos(lon), (n + h) * std::cos(lat) * std::sin(lon),
          (n * (1.0 - kWgsE2) + h) * std::sin(lat)};
}

// Fixed-point iteration on the latitude; near the surface it gains about
// three digits per step, so 1e-14 rad (sub-micrometre) takes 4-6 steps.
GeoPoint ecefToGeodetic(const Vec3& e) {
  const double p = std::hypot(e.x(), e.y());
  const double lon = std::atan2(e.y(), e.x());
  double lat = std::atan2(e.z(), p * (1.0 - kWgsE2));
  double h = 0.0;
  for (int i = 0; i < 12; ++i) {
    const double s = std::sin(lat);
    const double n = kWgsA / std::sqrt(1.0 - kWgsE2 * s * s);
    h = p / std::cos(lat) - n;
    const double next = std::atan2(e.z(), p * (1.0 - kWgsE2 * n / (n + h)));
    const bool done = std::abs(next - lat) < 1e-14;
    lat = next;
    if (done) break;
  }
  return {lat * kRadToDeg, lon * kRadToDeg, h};
}

// Columns of the ENU -> ECEF rotation at (lat, lon): east, north, up.
Mat3 enuToEcef(double lat, double lon) {
  Mat3 r;
  r.col(0) << -std::sin(lon), std::cos(lon), 0.0;
  r.col(1) << -std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat);
  r.col(2) << std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat);
  return r;
}

QString coord(double deg) { return QString::number(deg, 'f', 9); }
QString metres(double m) { return QString::number(m, 'f', 3); }

/// The walk's start (metadata `started`, ISO 8601), invalid when absent.
QDateTime startTime(const WalkExportData& data) {
  const std::string s = metaValue(data.meta, "started");
  if (s.empty()) return {};
  QDateTime t = QDateTime::fromString(QString::fromStdString(s), Qt::ISODateWithMs);
  if (!t.isValid()) t = QDateTime::fromString(QString::fromStdString(s), Qt::ISODate);
  return t.isValid() ? t.toUTC() : QDateTime();
}

QString isoTime(const QDateTime& start, double t) {
  return start.addMSecs(std::llround(t * 1000.0))
      .toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss.zzzZ"));
}

bool writeFile(const QString& path, const QByteArray& bytes, QString* error) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
    *error = ExportText::tr("Could not write %1: %2.")
                 .arg(QDir::toNativeSeparators(path), f.errorString());
    return false;
  }
  return true;
}

std::vector<Vec3> truthPositions(const WalkExportData& data) {
  std::vector<Vec3> p;
  p.reserve(data.truth.size());
  for (const auto& t : data.truth) p.push_back(t.p);
  return p;
}

QString kmlColor(std::uint32_t rgb) {
  // KML colours are aabbggrr.
  const unsigned r = (rgb >> 16) & 0xFF, g = (rgb >> 8) & 0xFF, b = rgb & 0xFF;
  return QStringLiteral("ff%1%2%3")
      .arg(b, 2, 16, QLatin1Char('0'))
      .arg(g, 2, 16, QLatin1Char('0'))
      .arg(r, 2, 16, QLatin1Char('0'));
}

QJsonObject filterMetrics(const WalkExportData& data, EstimatorId id) {
  if (!data.metrics.is_object() || !data.metrics.contains("filters")) return {};
  const auto& f = data.metrics["filters"];
  const char* name = estimatorName(id);
  if (!f.is_object() || !f.contains(name)) return {};
  return QJsonDocument::fromJson(QByteArray::fromStdString(f[name].dump())).object();
}

}  // namespace

Vec3 planToEnu(const GeoAnchor& anchor, const Vec3& local) {
  // Plan +y at bearing h (clockwise from north), plan +x at bearing h + 90.
  const double h = anchor.headingDeg * kDegToRad;
  const double c = std::cos(h), s = std::sin(h);
  return {c * local.x() + s * local.y(), -s * local.x() + c * local.y(), local.z()};
}

GeoPoint localToGeodetic(const GeoAnchor& anchor, const Vec3& local) {
  const double lat = anchor.latitudeDeg * kDegToRad, lon = anchor.longitudeDeg * kDegToRad;
  const Vec3 ecef =
      geodeticToEcef(lat, lon, anchor.altitudeM) + enuToEcef(lat, lon) * planToEnu(anchor, local);
  return ecefToGeodetic(ecef);
}

Vec3 geodeticToLocal(const GeoAnchor& anchor, const GeoPoint& point) {
  const double lat = anchor.latitudeDeg * kDegToRad, lon = anchor.longitudeDeg * kDegToRad;
  const Vec3 d = geodeticToEcef(point.latitudeDeg * kDegToRad, point.longitudeDeg * kDegToRad,
                                point.altitudeM) -
                 geodeticToEcef(lat, lon, anchor.altitudeM);
  const Vec3 enu = enuToEcef(lat, lon).transpose() * d;
  const double h = anchor.headingDeg * kDegToRad;
  const double c = std::cos(h), s = std::sin(h);
  return {c * enu.x() - s * enu.y(), s * enu.x() + c * enu.y(), enu.z()};
}

std::optional<TrackFormat> trackFormatFromName(const QString& name) {
  const QString n = name.toLower();
  if (n == QLatin1String("csv")) return TrackFormat::Csv;
  if (n == QLatin1String("geojson") || n == QLatin1String("json")) return TrackFormat::GeoJson;
  if (n == QLatin1String("gpx")) return TrackFormat::Gpx;
  if (n == QLatin1String("kml")) return TrackFormat::Kml;
  return std::nullopt;
}

QString trackFormatSuffix(TrackFormat f) {
  switch (f) {
    case TrackFormat::Csv:
      return QStringLiteral("csv");
    case TrackFormat::GeoJson:
      return QStringLiteral("geojson");
    case TrackFormat::Gpx:
      return QStringLiteral("gpx");
    case TrackFormat::Kml:
      return QStringLiteral("kml");
  }
  return {};
}

bool needsAnchor(TrackFormat f) { return f != TrackFormat::Csv; }

QString noAnchorMessage() {
  return ExportText::tr(
      "This walk has no anchor on the globe, so only local metres can be exported (the track "
      "CSV); set the floor plan's latitude, longitude and heading to export GeoJSON, GPX or KML.");
}

QByteArray geoJsonDocument(const WalkExportData& data, const GeoAnchor& anchor) {
  auto line = [&](const std::vector<Vec3>& pts) {
    QJsonArray coords;
    for (const Vec3& p : pts) {
      const GeoPoint g = localToGeodetic(anchor, p);
      coords.append(QJsonArray{g.longitudeDeg, g.latitudeDeg, std::round(g.altitudeM * 1e3) / 1e3});
    }
    return QJsonObject{{"type", "LineString"}, {"coordinates", coords}};
  };
  const QDateTime start = startTime(data);
  QJsonArray features;
  for (const ExportTrack& tr : data.tracks) {
    std::vector<Vec3> pts;
    pts.reserve(tr.rows.size());
    for (const auto& r : tr.rows) pts.push_back(r.p);
    QJsonObject props{
        {"filter", QString::fromLatin1(estimatorName(tr.id))},
        {"name", estimatorLabel(tr.id)},
        {"log", data.logName},
        {"points", static_cast<qint64>(tr.rows.size())},
        {"stroke", QStringLiteral("#%1").arg(estimatorRgb(tr.id), 6, 16, QLatin1Char('0'))}};
    if (!tr.rows.empty()) {
      props["t_start_s"] = tr.rows.front().t;
      props["t_end_s"] = tr.rows.back().t;
      if (start.isValid()) {
        props["time_start"] = isoTime(start, tr.rows.front().t);
        props["time_end"] = isoTime(start, tr.rows.back().t);
      }
    }
    const QJsonObject m = filterMetrics(data, tr.id);
    if (!m.isEmpty()) props["metrics"] = m;
    if (!data.aligned.isEmpty()) props["aligned"] = data.aligned;
    features.append(
        QJsonObject{{"type", "Feature"}, {"geometry", line(pts)}, {"properties", props}});
  }
  if (!data.truth.empty()) {
    features.append(QJsonObject{{"type", "Feature"},
                                {"geometry", line(truthPositions(data))},
                                {"properties", QJsonObject{{"name", "truth"}, {"role", "truth"}}}});
  }
  for (std::size_t i = 0; i < data.checkpoints.size(); ++i) {
    const Checkpoint& c = data.checkpoints[i];
    const GeoPoint g = localToGeodetic(anchor, Vec3(c.x, c.y, 0.0));
    features.append(QJsonObject{
        {"type", "Feature"},
        {"geometry", QJsonObject{{"type", "Point"},
                                 {"coordinates", QJsonArray{g.longitudeDeg, g.latitudeDeg}}}},
        {"properties", QJsonObject{{"role", "checkpoint"},
                                   {"index", static_cast<qint64>(i)},
                                   {"name", QString::fromStdString(c.label)}}}});
  }
  QJsonObject anchorObj{{"latitude_deg", anchor.latitudeDeg},
                        {"longitude_deg", anchor.longitudeDeg},
                        {"heading_deg", anchor.headingDeg},
                        {"altitude_m", anchor.altitudeM}};
  QJsonObject root{{"type", "FeatureCollection"},
                   {"features", features},
                   {"footnav_anchor", anchorObj},
                   {"footnav_log", data.logName}};
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

QByteArray gpxDocument(const WalkExportData& data, const GeoAnchor& anchor) {
  QByteArray out;
  QXmlStreamWriter w(&out);
  w.setAutoFormatting(true);
  w.writeStartDocument();
  w.writeDefaultNamespace(QStringLiteral("http://www.topografix.com/GPX/1/1"));
  w.writeStartElement(QStringLiteral("gpx"));
  w.writeAttribute(QStringLiteral("version"), QStringLiteral("1.1"));
  w.writeAttribute(QStringLiteral("creator"), QStringLiteral("footnav"));
  const QDateTime start = startTime(data);
  w.writeStartElement(QStringLiteral("metadata"));
  w.writeTextElement(QStringLiteral("name"), data.logName);
  if (start.isValid()) w.writeTextElement(QStringLiteral("time"), isoTime(start, 0.0));
  w.writeEndElement();
  auto point = [&](const QString& tag, const Vec3& p, double t, bool timed) {
    const GeoPoint g = localToGeodetic(anchor, p);
    w.writeStartElement(tag);
    w.writeAttribute(QStringLiteral("lat"), coord(g.latitudeDeg));
    w.writeAttribute(QStringLiteral("lon"), coord(g.longitudeDeg));
    w.writeTextElement(QStringLiteral("ele"), metres(g.altitudeM));
    if (timed && start.isValid()) w.writeTextElement(QStringLiteral("time"), isoTime(start, t));
  };
  for (const Checkpoint& c : data.checkpoints) {  // GPX 1.1: wpt before trk
    point(QStringLiteral("wpt"), Vec3(c.x, c.y, 0.0), 0.0, false);
    if (!c.label.empty())
      w.writeTextElement(QStringLiteral("name"), QString::fromStdString(c.label));
    w.writeEndElement();
  }
  auto track = [&](const QString& name, const auto& rows) {
    w.writeStartElement(QStringLiteral("trk"));
    w.writeTextElement(QStringLiteral("name"), name);
    w.writeStartElement(QStringLiteral("trkseg"));
    for (const auto& r : rows) {
      point(QStringLiteral("trkpt"), r.p, r.t, true);
      w.writeEndElement();
    }
    w.writeEndElement();
    w.writeEndElement();
  };
  for (const ExportTrack& tr : data.tracks) track(estimatorLabel(tr.id), tr.rows);
  if (!data.truth.empty()) track(QStringLiteral("truth"), data.truth);
  w.writeEndElement();
  w.writeEndDocument();
  return out;
}

QByteArray kmlDocument(const WalkExportData& data, const GeoAnchor& anchor) {
  QByteArray out;
  QXmlStreamWriter w(&out);
  w.setAutoFormatting(true);
  w.writeStartDocument();
  w.writeDefaultNamespace(QStringLiteral("http://www.opengis.net/kml/2.2"));
  w.writeStartElement(QStringLiteral("kml"));
  w.writeStartElement(QStringLiteral("Document"));
  w.writeTextElement(QStringLiteral("name"), data.logName);
  auto style = [&](const QString& id, std::uint32_t rgb) {
    w.writeStartElement(QStringLiteral("Style"));
    w.writeAttribute(QStringLiteral("id"), id);
    w.writeStartElement(QStringLiteral("LineStyle"));
    w.writeTextElement(QStringLiteral("color"), kmlColor(rgb));
    w.writeTextElement(QStringLiteral("width"), QStringLiteral("3"));
    w.writeEndElement();
    w.writeEndElement();
  };
  for (const ExportTrack& tr : data.tracks)
    style(QString::fromLatin1(estimatorName(tr.id)), estimatorRgb(tr.id));
  style(QStringLiteral("truth"), 0x505058);
  auto placemark = [&](const QString& name, const QString& styleId, const std::vector<Vec3>& pts) {
    QString coords;
    coords.reserve(static_cast<qsizetype>(pts.size()) * 40);
    for (const Vec3& p : pts) {
      const GeoPoint g = localToGeodetic(anchor, p);
      coords += coord(g.longitudeDeg) + QLatin1Char(',') + coord(g.latitudeDeg) + QLatin1Char(',') +
                metres(g.altitudeM) + QLatin1Char(' ');
    }
    w.writeStartElement(QStringLiteral("Placemark"));
    w.writeTextElement(QStringLiteral("name"), name);
    w.writeTextElement(QStringLiteral("styleUrl"), QLatin1Char('#') + styleId);
    w.writeStartElement(QStringLiteral("LineString"));
    w.writeTextElement(QStringLiteral("tessellate"), QStringLiteral("1"));
    w.writeTextElement(QStringLiteral("coordinates"), coords.trimmed());
    w.writeEndElement();
    w.writeEndElement();
  };
  for (const ExportTrack& tr : data.tracks) {
    std::vector<Vec3> pts;
    pts.reserve(tr.rows.size());
    for (const auto& r : tr.rows) pts.push_back(r.p);
    placemark(estimatorLabel(tr.id), QString::fromLatin1(estimatorName(tr.id)), pts);
  }
  if (!data.truth.empty())
    placemark(QStringLiteral("truth"), QStringLiteral("truth"), truthPositions(data));
  for (std::size_t i = 0; i < data.checkpoints.size(); ++i) {
    const Checkpoint& c = data.checkpoints[i];
    const GeoPoint g = localToGeodetic(anchor, Vec3(c.x, c.y, 0.0));
    w.writeStartElement(QStringLiteral("Placemark"));
    w.writeTextElement(QStringLiteral("name"),
                       c.label.empty() ? QString::number(i + 1) : QString::fromStdString(c.label));
    w.writeStartElement(QStringLiteral("Point"));
    w.writeTextElement(QStringLiteral("coordinates"),
                       coord(g.longitudeDeg) + QLatin1Char(',') + coord(g.latitudeDeg));
    w.writeEndElement();
    w.writeEndElement();
  }
  w.writeEndElement();
  w.writeEndElement();
  w.writeEndDocument();
  return out;
}

ExportResult exportTracks(const WalkExportData& data, TrackFormat format, const QString& path,
                          const std::optional<GeoAnchor>& anchor) {
  ExportResult res;
  if (data.tracks.empty()) {
    res.message = ExportText::tr("There is no track to export yet: load or record a walk first.");
    return res;
  }
  if (needsAnchor(format) && !anchor) {
    res.message = noAnchorMessage();
    return res;
  }
  if (format == TrackFormat::Csv) {
    if (!QDir().mkpath(path)) {
      res.message =
          ExportText::tr("Could not create the folder %1.").arg(QDir::toNativeSeparators(path));
      return res;
    }
    const std::string config = toJson(data.config).dump();
    const QString version = QCoreApplication::applicationVersion();
    for (const ExportTrack& tr : data.tracks) {
      Metadata comments = {{"footnav track", "v1"},
                           {"filter", estimatorName(tr.id)},
                           {"log", data.logName.toStdString()},
                           {"generator", ("footnav " + version).trimmed().toStdString()},
                           {"config_source", data.configSource.toStdString()},
                           {"config", config}};
      if (!data.aligned.isEmpty()) comments.emplace_back("aligned", data.aligned.toStdString());
      const QString file =
          QDir(path).filePath(QStringLiteral("track_%1.csv").arg(estimatorName(tr.id)));
      try {
        io::writeTrackFile(file.toStdString(), tr.rows, comments);
      } catch (const std::exception& e) {
        res.message = ExportText::tr("Could not write %1: %2")
                          .arg(QDir::toNativeSeparators(file), QString::fromUtf8(e.what()));
        return res;
      }
      res.files << file;
    }
    res.ok = true;
    res.message = ExportText::tr("Wrote %n track file(s) in local metres to %1.", nullptr,
                                 static_cast<int>(res.files.size()))
                      .arg(QDir::toNativeSeparators(path));
    return res;
  }
  QByteArray bytes;
  if (format == TrackFormat::GeoJson) bytes = geoJsonDocument(data, *anchor);
  if (format == TrackFormat::Gpx) bytes = gpxDocument(data, *anchor);
  if (format == TrackFormat::Kml) bytes = kmlDocument(data, *anchor);
  QString error;
  if (!writeFile(path, bytes, &error)) {
    res.message = error;
    return res;
  }
  res.ok = true;
  res.files << path;
  res.message = ExportText::tr("Wrote %1 (%2).")
                    .arg(QDir::toNativeSeparators(path), trackFormatSuffix(format).toUpper());
  return res;
}

}  // namespace footnav::app
