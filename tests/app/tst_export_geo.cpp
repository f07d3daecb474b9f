// Track export (issue 6): GeoJSON parsed back with QJsonDocument, GPX and KML
// with QXmlStreamReader, the anchor's heading, the refusal without an anchor,
// and the track CSV of log-format.md section 4 read back with io::readTrack.
#include "app/export/geo_export.hpp"

#include "nav/config_json.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

#include <cmath>
#include <limits>

using namespace footnav;
using namespace footnav::app;

namespace {

constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kE2 = kF * (2.0 - kF);

GeoAnchor zurich() { return {47.376887, 8.541694, 0.0, 408.0}; }

WalkExportData sampleWalk() {
  WalkExportData d;
  d.logName = QStringLiteral("walk.csv");
  d.meta = {{"rate_hz", "100"}, {"started", "2026-12-12T10:42:00Z"}};
  d.config.detector.accVarMax = 0.75;
  for (EstimatorId id : {EstimatorId::Ins, EstimatorId::Kf, EstimatorId::Oekf}) {
    ExportTrack t;
    t.id = id;
    for (int i = 0; i <= 10; ++i) {
      io::TrackRow r;
      r.t = 0.5 * i;
      r.p = Vec3(10.0 * i, 0.1 * static_cast<int>(id) * i, 0.0);
      r.zupt = i % 2 == 0;
      t.rows.push_back(r);
    }
    d.tracks.push_back(t);
  }
  d.truth = {{0.0, Vec3(0, 0, 0)}, {5.0, Vec3(100, 0, 0)}};
  d.checkpoints = {{0.0, 0.0, "start"}, {100.0, 0.0, "end"}};
  return d;
}

QByteArray readAll(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.readAll();
}

struct XmlCounts {
  QString rootNs;
  QString rootName;
  QMap<QString, int> elements;
  QStringList times;
  QStringList coordinates;
  bool error = false;
  QString errorString;
};

XmlCounts parseXml(const QByteArray& bytes) {
  XmlCounts c;
  QXmlStreamReader r(bytes);
  while (!r.atEnd()) {
    r.readNext();
    if (!r.isStartElement()) continue;
    if (c.rootName.isEmpty()) {
      c.rootName = r.name().toString();
      c.rootNs = r.namespaceUri().toString();
    }
    c.elements[r.name().toString()]++;
    if (r.name() == QLatin1String("time"))
      c.times << r.readElementText();
    else if (r.name() == QLatin1String("coordinates"))
      c.coordinates << r.readElementText();
  }
  c.error = r.hasError();
  c.errorString = r.errorString();
  return c;
}

}  // namespace

class TestExportGeo : public QObject {
  Q_OBJECT

 private slots:
  void eastPointLandsAtExpectedLongitude() {
    const GeoAnchor a = zurich();
    const GeoPoint g = localToGeodetic(a, Vec3(100.0, 0.0, 0.0));
    // Independent: moving 100 m along the east unit vector, perpendicular to
    // the meridian plane, from a point at distance p of the polar axis.
    const double lat = a.latitudeDeg * kDegToRad;
    const double n = kA / std::sqrt(1.0 - kE2 * std::sin(lat) * std::sin(lat));
    const double p = (n + a.altitudeM) * std::cos(lat);
    const double expectedLon = a.longitudeDeg + std::atan(100.0 / p) * kRadToDeg;
    const double mmInDeg = 0.001 / p * kRadToDeg;
    QVERIFY2(std::abs(g.longitudeDeg - expectedLon) < mmInDeg,
             qPrintable(QString::number(g.longitudeDeg - expectedLon, 'g', 6)));
    // The tangent plane leaves the ellipsoid: 100 m away it is d^2/2R ~ 0.8 mm higher.
    QVERIFY(std::abs(g.altitudeM - a.altitudeM - 100.0 * 100.0 / (2.0 * n)) < 1e-4);
    // Latitude barely moves (the east vector is horizontal at the anchor).
    QVERIFY(std::abs(g.latitudeDeg - a.latitudeDeg) < 1e-6);
  }

  void roundTripIsExact() {
    GeoAnchor a = zurich();
    a.headingDeg = 33.0;
    for (const Vec3& p : {Vec3(1000, -250, 3), Vec3(-700, 700, 0), Vec3(0.001, 0, 0)}) {
      const Vec3 back = geodeticToLocal(a, localToGeodetic(a, p));
      QVERIFY2((back - p).norm() < 1e-6, qPrintable(QString::number((back - p).norm())));
    }
  }

  void headingRotatesThePlan() {
    GeoAnchor a = zurich();
    a.headingDeg = 90.0;  // the plan's +y points east
    const Vec3 enu = planToEnu(a, Vec3(0.0, 100.0, 0.0));
    QVERIFY(std::abs(enu.x() - 100.0) < 1e-9 && std::abs(enu.y()) < 1e-9);
    const Vec3 enuX = planToEnu(a, Vec3(100.0, 0.0, 0.0));  // +x then points south
    QVERIFY(std::abs(enuX.y() + 100.0) < 1e-9 && std::abs(enuX.x()) < 1e-9);
    const GeoPoint rotated = localToGeodetic(a, Vec3(0.0, 100.0, 0.0));
    a.headingDeg = 0.0;
    const GeoPoint east = localToGeodetic(a, Vec3(100.0, 0.0, 0.0));
    QVERIFY(std::abs(rotated.longitudeDeg - east.longitudeDeg) < 1e-12);
    QVERIFY(std::abs(rotated.latitudeDeg - east.latitudeDeg) < 1e-12);
    a.headingDeg = -30.0;  // +y 30 deg west of north: a point on +y goes north-west
    const GeoPoint nw = localToGeodetic(a, Vec3(0.0, 100.0, 0.0));
    QVERIFY(nw.latitudeDeg > a.latitudeDeg && nw.longitudeDeg < a.longitudeDeg);
  }

  void geoJsonParsesWithLonLatOrder() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("walk.geojson"));
    const GeoAnchor a = zurich();
    const ExportResult res = exportTracks(sampleWalk(), TrackFormat::GeoJson, path, a);
    QVERIFY2(res.ok, qPrintable(res.message));
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(readAll(path), &err);
    QCOMPARE(err.error, QJsonParseError::NoError);
    const QJsonObject root = doc.object();
    QCOMPARE(root["type"].toString(), QStringLiteral("FeatureCollection"));
    const QJsonArray features = root["features"].toArray();
    int lines = 0, points = 0;
    QStringList filters;
    for (const auto& f : features) {
      const QJsonObject geom = f.toObject()["geometry"].toObject();
      if (geom["type"].toString() == QLatin1String("LineString")) {
        ++lines;
        const QString filter = f.toObject()["properties"].toObject()["filter"].toString();
        if (!filter.isEmpty()) filters << filter;
        const QJsonArray coords = geom["coordinates"].toArray();
        QCOMPARE(coords.size(), filter.isEmpty() ? 2 : 11);
        // First vertex is the anchor itself: [lon, lat, alt].
        const QJsonArray first = coords.first().toArray();
        QVERIFY(std::abs(first[0].toDouble() - a.longitudeDeg) < 1e-9);
        QVERIFY(std::abs(first[1].toDouble() - a.latitudeDeg) < 1e-9);
        if (filter == QLatin1String("ins")) {  // (100, 0) m: 100 m east
          const QJsonArray last = coords.last().toArray();
          const GeoPoint g = localToGeodetic(a, Vec3(100.0, 0.0, 0.0));
          // Written with 9 decimals of a degree: well inside 1 mm (~1.3e-8 deg here).
          const double mmInDeg = 0.001 / (kA * std::cos(a.latitudeDeg * kDegToRad)) * kRadToDeg;
          QVERIFY(std::abs(last[0].toDouble() - g.longitudeDeg) < mmInDeg / 10.0);
          QVERIFY(std::abs(last[1].toDouble() - g.latitudeDeg) < mmInDeg / 10.0);
          QVERIFY(last[0].toDouble() > a.longitudeDeg);
        }
      } else if (geom["type"].toString() == QLatin1String("Point")) {
        ++points;
      }
    }
    QCOMPARE(lines, 4);  // three estimators + truth
    QCOMPARE(points, 2);
    QCOMPARE(filters, (QStringList{"ins", "kf", "oekf"}));
  }

  void gpxParsesWithNamespaceAndTimes() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("walk.gpx"));
    const ExportResult res = exportTracks(sampleWalk(), TrackFormat::Gpx, path, zurich());
    QVERIFY2(res.ok, qPrintable(res.message));
    const XmlCounts c = parseXml(readAll(path));
    QVERIFY2(!c.error, qPrintable(c.errorString));
    QCOMPARE(c.rootName, QStringLiteral("gpx"));
    QCOMPARE(c.rootNs, QStringLiteral("http://www.topografix.com/GPX/1/1"));
    QCOMPARE(c.elements.value("trk"), 4);
    QCOMPARE(c.elements.value("trkpt"), 3 * 11 + 2);
    QCOMPARE(c.elements.value("wpt"), 2);
    QVERIFY(c.times.contains(QStringLiteral("2026-12-12T10:42:00.000Z")));  // metadata
    QVERIFY(c.times.contains(QStringLiteral("2026-12-12T10:42:05.000Z")));  // t = 5 s
  }

  void gpxWithoutStartHasNoTimes() {
    WalkExportData d = sampleWalk();
    d.meta.clear();
    const XmlCounts c = parseXml(gpxDocument(d, zurich()));
    QVERIFY(!c.error);
    QCOMPARE(c.elements.value("time"), 0);
    QCOMPARE(c.elements.value("trkpt"), 35);
  }

  void kmlParsesWithNamespace() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("walk.kml"));
    const ExportResult res = exportTracks(sampleWalk(), TrackFormat::Kml, path, zurich());
    QVERIFY2(res.ok, qPrintable(res.message));
    const XmlCounts c = parseXml(readAll(path));
    QVERIFY2(!c.error, qPrintable(c.errorString));
    QCOMPARE(c.rootName, QStringLiteral("kml"));
    QCOMPARE(c.rootNs, QStringLiteral("http://www.opengis.net/kml/2.2"));
    QCOMPARE(c.elements.value("Placemark"), 4 + 2);
    QCOMPARE(c.elements.value("LineString"), 4);
    QCOMPARE(c.coordinates.size(), 6);
    const QStringList tuples = c.coordinates.first().split(QLatin1Char(' '));
    QCOMPARE(tuples.size(), 11);
    const QStringList lonLatAlt = tuples.first().split(QLatin1Char(','));
    QCOMPARE(lonLatAlt.size(), 3);
    QVERIFY(std::abs(lonLatAlt[0].toDouble() - zurich().longitudeDeg) < 1e-9);  // lon first
  }

  void freeTextIsEscaped() {
    WalkExportData d = sampleWalk();
    d.logName = QStringLiteral("walk <1> & \"2\" 'ü'.csv");
    d.checkpoints[0].label = "door <A>";
    for (const QByteArray& doc : {gpxDocument(d, zurich()), kmlDocument(d, zurich())}) {
      QXmlStreamReader r(doc);
      QStringList names;
      while (!r.atEnd()) {
        r.readNext();
        if (r.isStartElement() && r.name() == QLatin1String("name")) names << r.readElementText();
      }
      QVERIFY2(!r.hasError(), qPrintable(r.errorString()));
      QVERIFY(names.contains(d.logName));
      QVERIFY(names.contains(QStringLiteral("door <A>")));
    }
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(geoJsonDocument(d, zurich()), &err);
    QCOMPARE(err.error, QJsonParseError::NoError);
    QCOMPARE(doc.object()["footnav_log"].toString(), d.logName);
  }

  void nonFinitePointsAreLeftOutAndCounted() {
    WalkExportData d = sampleWalk();
    d.tracks[1].rows[4].p.x() = kNaN;  // a diverged KF sample
    d.tracks[1].rows[0].p.y() = std::numeric_limits<double>::infinity();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("w.geojson"));
    const ExportResult res = exportTracks(d, TrackFormat::GeoJson, path, zurich());
    QVERIFY2(res.ok, qPrintable(res.message));
    QVERIFY2(res.message.contains(QStringLiteral("2 point(s)")), qPrintable(res.message));
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(readAll(path), &err);
    QCOMPARE(err.error, QJsonParseError::NoError);
    const QJsonArray kf = doc.object()["features"]
                              .toArray()[1]
                              .toObject()["geometry"]
                              .toObject()["coordinates"]
                              .toArray();
    QCOMPARE(kf.size(), 9);
    for (const QByteArray& x : {gpxDocument(d, zurich()), kmlDocument(d, zurich())}) {
      QVERIFY(!x.contains("nan") && !x.contains("inf"));
      QVERIFY(!parseXml(x).error);
    }
    QCOMPARE(parseXml(gpxDocument(d, zurich())).elements.value("trkpt"), 33);
  }

  void geoFormatsRefusedWithoutAnchor() {
    QTemporaryDir dir;
    for (TrackFormat f : {TrackFormat::GeoJson, TrackFormat::Gpx, TrackFormat::Kml}) {
      const QString path = dir.filePath(QStringLiteral("walk.") + trackFormatSuffix(f));
      const ExportResult res = exportTracks(sampleWalk(), f, path, std::nullopt);
      QVERIFY(!res.ok);
      QCOMPARE(res.message, noAnchorMessage());
      QVERIFY(res.message.contains(QStringLiteral("no anchor")));
      QVERIFY(res.message.contains(QStringLiteral("local metres")));
      QVERIFY(!QFile::exists(path));
    }
  }

  void trackCsvKeepsLocalMetresAndParameters() {
    QTemporaryDir dir;
    const WalkExportData d = sampleWalk();
    const ExportResult res = exportTracks(d, TrackFormat::Csv, dir.path(), std::nullopt);
    QVERIFY2(res.ok, qPrintable(res.message));
    QCOMPARE(res.files.size(), 3);
    const QString kf = dir.filePath(QStringLiteral("track_kf.csv"));
    const auto rows = io::readTrack(kf.toStdString());
    QCOMPARE(rows.size(), std::size_t{11});
    QVERIFY(std::abs(rows.back().p.x() - 100.0) < 1e-6);
    QVERIFY(rows.front().zupt && !rows[1].zupt);
    const QString text = QString::fromUtf8(readAll(kf));
    QVERIFY(text.contains(QStringLiteral("# log: walk.csv")));
    QVERIFY(text.contains(QStringLiteral("# filter: kf")));
    const int at = text.indexOf(QStringLiteral("# config: "));
    QVERIFY(at >= 0);
    const QString line = text.mid(at + 10, text.indexOf(QLatin1Char('\n'), at) - at - 10);
    const PipelineConfig back = configFromJson(nlohmann::json::parse(line.toStdString()));
    QCOMPARE(QString::fromStdString(toJson(back).dump()),
             QString::fromStdString(toJson(d.config).dump()));
    QVERIFY(text.contains(QStringLiteral("t,x,y,z,vx,vy,vz,roll,pitch,yaw,zupt")));
  }

  void emptyWalkIsRefused() {
    QTemporaryDir dir;
    const ExportResult res = exportTracks(WalkExportData{}, TrackFormat::Csv, dir.path(), {});
    QVERIFY(!res.ok);
    QVERIFY(!res.message.isEmpty());
  }

  void unwritablePathIsReported() {
    const ExportResult res = exportTracks(sampleWalk(), TrackFormat::Kml,
                                          QStringLiteral("/proc/footnav/none.kml"), zurich());
    QVERIFY(!res.ok);
    QVERIFY(res.message.contains(QStringLiteral("none.kml")));
  }

  void formatNames() {
    QCOMPARE(trackFormatFromName(QStringLiteral("GPX")), std::optional(TrackFormat::Gpx));
    QCOMPARE(trackFormatFromName(QStringLiteral("geojson")), std::optional(TrackFormat::GeoJson));
    QVERIFY(!trackFormatFromName(QStringLiteral("shp")));
    QVERIFY(!needsAnchor(TrackFormat::Csv) && needsAnchor(TrackFormat::Kml));
  }
};

QTEST_GUILESS_MAIN(TestExportGeo)
#include "tst_export_geo.moc"
