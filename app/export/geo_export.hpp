// Trajectory export (issue 6, "Export"): the track CSV of log-format.md
// section 4 per estimator, and, once the floor plan is anchored on the globe,
// GeoJSON (RFC 7946), GPX 1.1 and KML 2.2. Local frame: ENU metres of the
// plan (x east of the plan, y the plan's "up"); the anchor says where the
// plan's origin is on WGS-84 and which way its +y axis points.
//
// Local -> WGS-84 is exact for a local tangent plane at the anchor: ENU ->
// ECEF (rotation about the anchor) -> geodetic latitude, longitude and
// ellipsoidal height (iterated to below 1e-12 rad). No small-area
// approximation is involved, so the only deviation from "the plan is the
// tangent plane" is the plane itself: a point at z = 0 1 km from the anchor
// lies 7.8 cm above the ellipsoid (d^2 / 2R), and its horizontal position is
// exact to the float precision of the coordinates written (9 decimals of a
// degree, 0.1 mm). See docs/export.md.
#pragma once

#include "app/export/export_data.hpp"

#include <QString>
#include <QStringList>

#include <optional>

namespace footnav::app {

/// Where the plan's local origin is on the globe.
struct GeoAnchor {
  double latitudeDeg = 0.0;   ///< WGS-84 geodetic latitude, north positive
  double longitudeDeg = 0.0;  ///< east positive
  /// Direction of the plan's +y axis, degrees clockwise from true north
  /// (a compass bearing): 0 = +y is north, 90 = +y is east.
  double headingDeg = 0.0;
  double altitudeM = 0.0;  ///< ellipsoidal height of the origin, m
};

struct GeoPoint {
  double latitudeDeg = 0.0;
  double longitudeDeg = 0.0;
  double altitudeM = 0.0;
};

/// The tangent plane at an anchor, with the anchor's ECEF position and the
/// plan -> ECEF rotation computed once (a conversion then costs one rotation
/// and a few iterations of the latitude).
class LocalTangentPlane {
 public:
  explicit LocalTangentPlane(const GeoAnchor& anchor);
  [[nodiscard]] GeoPoint toGeodetic(const Vec3& local) const;
  [[nodiscard]] Vec3 toLocal(const GeoPoint& point) const;

 private:
  Vec3 m_originEcef;
  Mat3 m_planToEcef;  ///< columns: plan x, plan y, up in ECEF
};

/// Local plan metres -> WGS-84 (exact tangent plane at the anchor).
[[nodiscard]] GeoPoint localToGeodetic(const GeoAnchor& anchor, const Vec3& local);
/// The inverse: WGS-84 -> local plan metres.
[[nodiscard]] Vec3 geodeticToLocal(const GeoAnchor& anchor, const GeoPoint& point);
/// Plan metres -> true east/north/up metres at the anchor (rotation by the heading).
[[nodiscard]] Vec3 planToEnu(const GeoAnchor& anchor, const Vec3& local);

enum class TrackFormat { Csv, GeoJson, Gpx, Kml };

/// "csv", "geojson", "gpx", "kml" (also the file suffix); nullopt otherwise.
[[nodiscard]] std::optional<TrackFormat> trackFormatFromName(const QString& name);
[[nodiscard]] QString trackFormatSuffix(TrackFormat f);
[[nodiscard]] bool needsAnchor(TrackFormat f);

struct ExportResult {
  bool ok = false;
  QString message;    ///< one sentence for the banner: what was written, or why not
  QStringList files;  ///< files written
};

/// Writes the tracks of `data`.
/// - Csv: `path` is a folder; writes PATH/track_<filter>.csv for each track
///   (the names `footnav-cli process --out` uses) with the comment block of
///   log-format.md section 4 (log, generator, every parameter).
/// - GeoJson, Gpx, Kml: `path` is the file; one line per estimator (plus the
///   truth and the checkpoints where given). Refused without an anchor.
[[nodiscard]] ExportResult exportTracks(const WalkExportData& data, TrackFormat format,
                                        const QString& path,
                                        const std::optional<GeoAnchor>& anchor);

/// The sentence `exportTracks` answers with when a geo format has no anchor.
[[nodiscard]] QString noAnchorMessage();

/// Document builders (exposed for tests and for the clipboard).
[[nodiscard]] QByteArray geoJsonDocument(const WalkExportData& data, const GeoAnchor& anchor);
[[nodiscard]] QByteArray gpxDocument(const WalkExportData& data, const GeoAnchor& anchor);
[[nodiscard]] QByteArray kmlDocument(const WalkExportData& data, const GeoAnchor& anchor);

}  // namespace footnav::app
