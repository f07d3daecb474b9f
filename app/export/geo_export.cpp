#include "app/export/geo_export.hpp"

#include "app/run_host.hpp"

#include "nav/config_json.hpp"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <limits>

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

// Bowring's method (Bowring 1976) iterated on the reduced latitude: for
// points within a few km of the surface the first step is good to about
// 0.1 mm and the second to far below a micrometre, so two steps suffice.
GeoPoint ecefToGeodetic(const Vec3& e) {
  constexpr double kB = kWgsA * (1.0 - kWgsF);
  constexpr double kEp2 = (kWgsA * kWgsA - kB * kB) / (kB * kB);
  const double p = std::hypot(e.x(), e.y());
  const double lon = std::atan2(e.y(), e.x());
  double beta = std::atan2(e.z() * kWgsA, p * kB);
  double lat = 0.0;
  for (int i = 0; i < 2; ++i) {
    const double sb = std::sin(beta), cb = std::cos(beta);
    lat = std::atan2(e.z() + kEp2 * kB * sb * sb * sb, p - kWgsE2 * kWgsA * cb * cb * cb);
    beta = std::atan((1.0 - kWgsF) * std::tan(lat));
  }
  const double sl = std::sin(lat), cl = std::cos(lat);
  const double h = p * cl + e.z() * sl - kWgsA * std::sqrt(1.0 - kWgsE2 * sl * sl);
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

/// The walk's start (metadata `started`, ISO 8601), invalid when absent.
QDateTime startTime(const WalkExportData& data) {
  const std::string s = metaValue(data.meta, "started");
  if (s.empty()) return {};
  QDateTime t = QDateTime::fromString(QString::fromStdString(s), Qt::ISODateWithMs);
  if (!t.isValid()) t = QDateTime::fromString(QString::fromStdString(s), Qt::ISODate);
  return t.isValid() ? t.toUTC() : QDateTime();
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

LocalTangentPlane::LocalTangentPlane(const GeoAnchor& anchor) {
  const double lat = anchor.latitudeDeg * kDegToRad, lon = anchor.longitudeDeg * kDegToRad;
  m_originEcef = geodeticToEcef(lat, lon, anchor.altitudeM);
  const Mat3 enu = enuToEcef(lat, lon);
  // planToEnu as a matrix: columns are the plan axes in east/north/up.
  const Mat3 planToEnuM =
      (Mat3() << planToEnu(anchor, Vec3::UnitX()), planToEnu(anchor, Vec3::UnitY()), Vec3::UnitZ())
          .finished();
  m_planToEcef = enu * planToEnuM;
}

GeoPoint LocalTangentPlane::toGeodetic(const Vec3& local) const {
  return ecefToGeodetic(m_originEcef + m_planToEcef * local);
}

Vec3 LocalTangentPlane::toLocal(const GeoPoint& point) const {
  const Vec3 e = geodeticToEcef(point.latitudeDeg * kDegToRad, point.longitudeDeg * kDegToRad,
                                point.altitudeM);
  return m_planToEcef.transpose() * (e - m_originEcef);  // orthonormal: inverse = transpose
}

GeoPoint localToGeodetic(const GeoAnchor& anchor, const Vec3& local) {
  return LocalTangentPlane(anchor).toGeodetic(local);
}

Vec3 geodeticToLocal(const GeoAnchor& anchor, const GeoPoint& point) {
  return LocalTangentPlane(anchor).toLocal(point);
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

namespace {

/// Appends text to a byte buffer; the writers below emit their documents
/// directly (an hour at 100 Hz is a million points: no DOM, no per-point
/// QString), escaping only the few free-text fields.
class Out {
 public:
  explicit Out(std::size_t reserve) { m_b.reserve(static_cast<qsizetype>(reserve)); }
  Out& operator<<(const char* s) {
    m_b.append(s);
    return *this;
  }
  Out& operator<<(const QByteArray& s) {
    m_b.append(s);
    return *this;
  }
  Out& fixed(double v, int decimals) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    m_b.append(buf, r.ptr - buf);
    return *this;
  }
  Out& xml(const QString& text) {
    m_b.append(text.toHtmlEscaped().toUtf8());
    return *this;
  }
  Out& json(const QJsonValue& v) {  // a JSON value, compact
    m_b.append(QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact).chopped(1).mid(1));
    return *this;
  }
  [[nodiscard]] QByteArray take() { return std::move(m_b); }

 private:
  QByteArray m_b;
};

/// ISO 8601 UTC with milliseconds, fast (no QDateTime per point).
class TimeFormatter {
 public:
  explicit TimeFormatter(const QDateTime& start) : m_startMs(start.toMSecsSinceEpoch()) {}
  [[nodiscard]] QByteArray at(double t) const {
    const long long ms = m_startMs + std::llround(t * 1000.0);
    const long long secs = ms >= 0 ? ms / 1000 : (ms - 999) / 1000;
    if (secs != m_cachedSecs) {  // the date and time of day change once a second
      const std::time_t tt = static_cast<std::time_t>(secs);
      std::tm tm{};
      gmtime_r(&tt, &tm);
      char buf[32];
      const int n =
          std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.", tm.tm_year + 1900,
                        tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec);
      m_prefix = QByteArray(buf, n);
      m_cachedSecs = secs;
    }
    const int milli = static_cast<int>(ms - secs * 1000LL);
    const char tail[5] = {static_cast<char>('0' + milli / 100),
                          static_cast<char>('0' + milli / 10 % 10),
                          static_cast<char>('0' + milli % 10), 'Z', 0};
    return m_prefix + tail;
  }

 private:
  long long m_startMs;
  mutable long long m_cachedSecs = std::numeric_limits<long long>::min();
  mutable QByteArray m_prefix;
};

std::size_t pointCount(const WalkExportData& d) {
  std::size_t n = d.truth.size() + d.checkpoints.size();
  for (const auto& t : d.tracks) n += t.rows.size();
  return n;
}

std::size_t nonFinitePoints(const WalkExportData& d) {
  std::size_t n = 0;
  for (const auto& t : d.tracks) {
    for (const auto& r : t.rows) n += r.p.allFinite() ? 0 : 1;
  }
  for (const auto& t : d.truth) n += t.p.allFinite() ? 0 : 1;
  return n;
}

QString checkpointName(const Checkpoint& c, std::size_t i) {
  return c.label.empty() ? QString::number(i + 1) : QString::fromStdString(c.label);
}

}  // namespace

QByteArray geoJsonDocument(const WalkExportData& data, const GeoAnchor& anchor) {
  const LocalTangentPlane plane(anchor);
  Out o(pointCount(data) * 48 + 4096);
  auto line = [&](const auto& rows) {
    o << "\"geometry\":{\"type\":\"LineString\",\"coordinates\":[";
    bool first = true;
    for (const auto& r : rows) {
      if (!r.p.allFinite()) continue;  // a diverged estimate: left out, counted
      const GeoPoint g = plane.toGeodetic(r.p);
      o << (first ? "[" : ",[");
      o.fixed(g.longitudeDeg, 9) << ",";
      o.fixed(g.latitudeDeg, 9) << ",";
      o.fixed(g.altitudeM, 3) << "]";
      first = false;
    }
    o << "]}";
  };
  const QDateTime start = startTime(data);
  o << "{\"type\":\"FeatureCollection\",\n\"footnav_log\":";
  o.json(data.logName);
  o << ",\n\"footnav_anchor\":";
  o.json(QJsonObject{{"latitude_deg", anchor.latitudeDeg},
                     {"longitude_deg", anchor.longitudeDeg},
                     {"heading_deg", anchor.headingDeg},
                     {"altitude_m", anchor.altitudeM}});
  o << ",\n\"features\":[";
  bool firstFeature = true;
  auto feature = [&](const QJsonObject& props) {
    o << (firstFeature ? "\n{\"type\":\"Feature\",\"properties\":"
                       : ",\n{\"type\":\"Feature\",\"properties\":");
    o.json(props);
    o << ",";
    firstFeature = false;
  };
  for (const ExportTrack& tr : data.tracks) {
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
        const TimeFormatter tf(start);
        props["time_start"] = QString::fromLatin1(tf.at(tr.rows.front().t));
        props["time_end"] = QString::fromLatin1(tf.at(tr.rows.back().t));
      }
    }
    const QJsonObject m = filterMetrics(data, tr.id);
    if (!m.isEmpty()) props["metrics"] = m;
    if (!data.aligned.isEmpty()) props["aligned"] = data.aligned;
    feature(props);
    line(tr.rows);
    o << "}";
  }
  if (!data.truth.empty()) {
    feature(QJsonObject{{"name", "truth"}, {"role", "truth"}});
    line(data.truth);
    o << "}";
  }
  for (std::size_t i = 0; i < data.checkpoints.size(); ++i) {
    const Checkpoint& c = data.checkpoints[i];
    const GeoPoint g = plane.toGeodetic(Vec3(c.x, c.y, 0.0));
    QJsonObject props{{"role", "checkpoint"},
                      {"index", static_cast<qint64>(i)},
                      {"name", QString::fromStdString(c.label)}};
    if (i < data.checkpointDistM.size() && std::isfinite(data.checkpointDistM[i]))
      props["distance_to_oekf_m"] = std::round(data.checkpointDistM[i] * 1e4) / 1e4;
    feature(props);
    o << "\"geometry\":{\"type\":\"Point\",\"coordinates\":[";
    o.fixed(g.longitudeDeg, 9) << ",";
    o.fixed(g.latitudeDeg, 9) << "]}}";
  }
  o << "\n]}\n";
  return o.take();
}

QByteArray gpxDocument(const WalkExportData& data, const GeoAnchor& anchor) {
  const LocalTangentPlane plane(anchor);
  const QDateTime start = startTime(data);
  const TimeFormatter tf(start.isValid() ? start : QDateTime::fromMSecsSinceEpoch(0, Qt::UTC));
  Out o(pointCount(data) * (start.isValid() ? 110 : 75) + 4096);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<gpx xmlns=\"http://www.topografix.com/GPX/1/1\" version=\"1.1\" creator=\"footnav\">\n"
       "  <metadata>\n    <name>";
  o.xml(data.logName) << "</name>\n";
  if (start.isValid()) o << "    <time>" << tf.at(0.0) << "</time>\n";
  o << "  </metadata>\n";
  auto point = [&](const char* tag, const Vec3& p) {
    const GeoPoint g = plane.toGeodetic(p);
    o << "<" << tag << " lat=\"";
    o.fixed(g.latitudeDeg, 9) << "\" lon=\"";
    o.fixed(g.longitudeDeg, 9) << "\"><ele>";
    o.fixed(g.altitudeM, 3) << "</ele>";
  };
  for (std::size_t i = 0; i < data.checkpoints.size(); ++i) {  // GPX 1.1: wpt before trk
    const Checkpoint& c = data.checkpoints[i];
    o << "  ";
    point("wpt", Vec3(c.x, c.y, 0.0));
    o << "<name>";
    o.xml(checkpointName(c, i)) << "</name></wpt>\n";
  }
  auto track = [&](const QString& name, const auto& rows) {
    o << "  <trk>\n    <name>";
    o.xml(name) << "</name>\n    <trkseg>\n";
    for (const auto& r : rows) {
      if (!r.p.allFinite()) continue;  // a diverged estimate: left out, counted
      o << "      ";
      point("trkpt", r.p);
      if (start.isValid()) o << "<time>" << tf.at(r.t) << "</time>";
      o << "</trkpt>\n";
    }
    o << "    </trkseg>\n  </trk>\n";
  };
  for (const ExportTrack& tr : data.tracks) track(estimatorLabel(tr.id), tr.rows);
  if (!data.truth.empty()) track(QStringLiteral("truth"), data.truth);
  o << "</gpx>\n";
  return o.take();
}

QByteArray kmlDocument(const WalkExportData& data, const GeoAnchor& anchor) {
  const LocalTangentPlane plane(anchor);
  Out o(pointCount(data) * 40 + 4096);
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n  <name>";
  o.xml(data.logName) << "</name>\n";
  auto style = [&](const char* id, std::uint32_t rgb) {
    o << "  <Style id=\"" << id << "\"><LineStyle><color>" << kmlColor(rgb).toLatin1()
      << "</color><width>3</width></LineStyle></Style>\n";
  };
  for (const ExportTrack& tr : data.tracks) style(estimatorName(tr.id), estimatorRgb(tr.id));
  style("truth", 0x505058);
  auto placemark = [&](const QString& name, const char* styleId, const auto& rows) {
    o << "  <Placemark>\n    <name>";
    o.xml(name) << "</name>\n    <styleUrl>#" << styleId
                << "</styleUrl>\n    <LineString>\n      <tessellate>1</tessellate>\n"
                   "      <coordinates>";
    bool first = true;
    for (const auto& r : rows) {
      if (!r.p.allFinite()) continue;  // a diverged estimate: left out, counted
      const GeoPoint g = plane.toGeodetic(r.p);
      if (!first) o << " ";
      o.fixed(g.longitudeDeg, 9) << ",";
      o.fixed(g.latitudeDeg, 9) << ",";
      o.fixed(g.altitudeM, 3);
      first = false;
    }
    o << "</coordinates>\n    </LineString>\n  </Placemark>\n";
  };
  for (const ExportTrack& tr : data.tracks)
    placemark(estimatorLabel(tr.id), estimatorName(tr.id), tr.rows);
  if (!data.truth.empty()) placemark(QStringLiteral("truth"), "truth", data.truth);
  for (std::size_t i = 0; i < data.checkpoints.size(); ++i) {
    const Checkpoint& c = data.checkpoints[i];
    const GeoPoint g = plane.toGeodetic(Vec3(c.x, c.y, 0.0));
    o << "  <Placemark><name>";
    o.xml(checkpointName(c, i)) << "</name><Point><coordinates>";
    o.fixed(g.longitudeDeg, 9) << ",";
    o.fixed(g.latitudeDeg, 9) << "</coordinates></Point></Placemark>\n";
  }
  o << "</Document>\n</kml>\n";
  return o.take();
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
    for (const ExportTrack& tr : data.tracks) {
      // The comment lines of `footnav-cli process --out` (one implementation).
      const Metadata comments =
          trackComments(data.logName.toStdString(), estimatorName(tr.id), data.config,
                        data.configSource.toStdString(), !data.aligned.isEmpty());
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
  if (const std::size_t bad = nonFinitePoints(data); bad > 0) {
    res.message +=
        QLatin1Char(' ') + ExportText::tr("%n point(s) without a finite position were left out.",
                                          nullptr, static_cast<int>(bad));
  }
  return res;
}

}  // namespace footnav::app
