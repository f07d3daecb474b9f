// The one-page PDF report of a walk (issue 6, "Export"): title, log and
// metadata; the track image (INS, KF, OEKF, truth, checkpoints, metre grid,
// scale bar, the floor plan under it when calibrated); the seed paper's
// Table 4 comparison of INS, KF and OEKF from the `footnav-metrics/1` object
// (cli.md; algorithms.md 11); the east and north error curves; the receiver
// counters; and every parameter used. QPdfWriter + QPainter, QtGui only.
#pragma once

#include "app/export/export_data.hpp"

#include <QDateTime>
#include <QImage>
#include <QRectF>
#include <QString>
#include <QTransform>

class QPainter;

namespace footnav::app {

struct ReportOptions {
  QString title;            ///< default "footnav walk report"
  QImage plan;              ///< floor plan drawn under the tracks (optional)
  QTransform planToLocal;   ///< plan pixels -> local metres (PlanCalibration::imageToLocal)
  QDateTime generated;      ///< default: now
  int resolutionDpi = 300;  ///< of the PDF's painter
};

struct ReportResult {
  bool ok = false;
  QString message;  ///< one sentence: what was written, or why not
};

/// Writes the report as a one-page A4 PDF.
[[nodiscard]] ReportResult writeReportPdf(const QString& path, const WalkExportData& data,
                                          const ReportOptions& options = {});

/// Paints the report onto any device (PDF, printer, image): `page` is the
/// A4 page in device units, `dotsPerMm` the device's resolution.
void paintReport(QPainter& p, const QRectF& page, double dotsPerMm, const WalkExportData& data,
                 const ReportOptions& options);

}  // namespace footnav::app
