// The one-page PDF report (issue 6): a simulated walk processed by
// footnav-cli (the metrics of `process --json`, the tracks of `--out`) is
// written as a PDF that starts with %PDF, that pdfinfo (poppler) reports as
// one A4 page, and whose text holds the filters, the Table 4 rows and the
// parameters. The same painter renders onto a QImage for a preview.
#include "app/export/report_pdf.hpp"

#include "nav/config_json.hpp"

#include <QFile>
#include <QImage>
#include <QPainter>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <cstdlib>

using namespace footnav;
using namespace footnav::app;

namespace {

QString run(const QString& program, const QStringList& args, bool* ok) {
  QProcess p;
  p.start(program, args);
  *ok = p.waitForFinished(60000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
  if (!*ok) qWarning() << program << args << p.readAllStandardError();
  return QString::fromUtf8(p.readAllStandardOutput());
}

}  // namespace

class TestExportReport : public QObject {
  Q_OBJECT

  QTemporaryDir m_dir;
  WalkExportData m_data;

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    const QString log = m_dir.filePath(QStringLiteral("walk.csv"));
    const QString truth = m_dir.filePath(QStringLiteral("truth.csv"));
    const QString out = m_dir.filePath(QStringLiteral("out"));
    bool ok = false;
    run(QStringLiteral(FOOTNAV_CLI),
        {"simulate", "--route", "paper", "--out", log, "--truth", truth, "--seed", "3"}, &ok);
    QVERIFY(ok);
    const QString json = run(QStringLiteral(FOOTNAV_CLI),
                             {"process", log, "--truth", truth, "--out", out, "--json"}, &ok);
    QVERIFY(ok);
    m_data.logName = QStringLiteral("walk.csv");
    m_data.meta = io::readLog(log.toStdString()).meta;
    m_data.meta.emplace_back("started", "2026-12-12T10:42:00Z");
    m_data.truth = io::readTruth(truth.toStdString());
    m_data.metrics = nlohmann::json::parse(json.toStdString());
    m_data.checkpoints = {{0.0, 2.5, "start"}, {-2.9, 3.5, ""}, {1.04, 5.55, ""}};
    m_data.counters = {{QStringLiteral("frames ok"), 2104}, {QStringLiteral("CRC errors"), 0}};
    for (EstimatorId id : {EstimatorId::Ins, EstimatorId::Kf, EstimatorId::Oekf}) {
      const QString path = out + QStringLiteral("/track_%1.csv").arg(estimatorName(id));
      m_data.tracks.push_back({id, io::readTrack(path.toStdString())});
      QVERIFY(m_data.tracks.back().rows.size() > 1000);
    }
  }

  void pdfHasOnePage() {
    const QString path = m_dir.filePath(QStringLiteral("report.pdf"));
    QElapsedTimer timer;
    timer.start();
    const ReportResult res = writeReportPdf(path, m_data);
    qInfo("report written in %lld ms", static_cast<long long>(timer.elapsed()));
    QVERIFY2(res.ok, qPrintable(res.message));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.read(5), QByteArray("%PDF-"));
    QVERIFY(f.size() > 10000);
    f.close();
    if (qEnvironmentVariableIsSet("FOOTNAV_KEEP_REPORT"))
      QFile::copy(path, qEnvironmentVariable("FOOTNAV_KEEP_REPORT"));
    if (QStandardPaths::findExecutable(QStringLiteral("pdfinfo")).isEmpty())
      QSKIP("pdfinfo (poppler-utils) is not installed");
    bool ok = false;
    const QString info = run(QStringLiteral("pdfinfo"), {path}, &ok);
    QVERIFY2(ok, qPrintable(info));
    QVERIFY2(info.contains(QRegularExpression(QStringLiteral("Pages:\\s+1\\n"))), qPrintable(info));
    QVERIFY2(info.contains(QStringLiteral("(A4)")), qPrintable(info));
    if (QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty()) return;
    const QString text = run(QStringLiteral("pdftotext"), {path, QStringLiteral("-")}, &ok);
    QVERIFY(ok);
    for (const char* s :
         {"walk.csv", "INS", "KF", "OEKF", "(Table 4)", "East RMSE", "North residual rate", "CEP95",
          "East error", "North error", "lost samples", "frames ok", "detector.accVarMax = 0.15",
          "oekf.lambda = 10", "oekf.rho = 0.95", "kf.sigmaZupt = 0.01 m/s",
          "detector.gyroMax = 0.25 rad/s", "detector.type = multi-condition"}) {
      QVERIFY2(text.contains(QString::fromUtf8(s)), s);
    }
    // The OEKF's 2D RMSE from the metrics object appears in the table.
    const double rmse = m_data.metrics["filters"]["oekf"]["error"]["rmse_2d_m"].get<double>();
    QVERIFY(text.contains(QString::number(rmse, 'f', 3)));
  }

  void paintsOntoAnImage() {
    const double dotsPerMm = 3.0;
    QImage img(QSize(630, 891), QImage::Format_RGB32);
    img.fill(Qt::black);
    QPainter p(&img);
    paintReport(p, QRectF(0, 0, 630, 891), dotsPerMm, m_data, {});
    p.end();
    // The page is white, and the tracks are drawn in the estimators' colours.
    QCOMPARE(img.pixelColor(2, 2).rgb(), QColor(Qt::white).rgb());
    // Pixels of the OEKF's colour, allowing for antialiasing at the line's
    // edges (an exact-colour count depends on where the line falls).
    const QColor oekf(estimatorRgb(EstimatorId::Oekf));
    int coloured = 0;
    for (int y = 0; y < img.height(); ++y) {
      for (int x = 0; x < img.width(); ++x) {
        const QColor c = img.pixelColor(x, y);
        if (std::abs(c.red() - oekf.red()) + std::abs(c.green() - oekf.green()) +
                std::abs(c.blue() - oekf.blue()) <=
            48)
          ++coloured;
      }
    }
    qInfo("OEKF-coloured pixels: %d", coloured);
    QVERIFY(coloured > 200);
  }

  void checkpointsOnlyWalkOnAFloorPlan() {
    // The same walk judged against checkpoints only (no timed truth), drawn
    // over a floor plan: the table shows the checkpoint rows, the curves say why
    // they are empty, and the plan is under the tracks.
    const QString cps = m_dir.filePath(QStringLiteral("cps.csv"));
    QFile f(cps);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("x,y,label\n0,2.5,start\n-2.9,3.5,\n1.04,5.55,\n0.1,2.6,end\n");
    f.close();
    bool ok = false;
    const QString json =
        run(QStringLiteral(FOOTNAV_CLI),
            {"process", m_dir.filePath(QStringLiteral("walk.csv")), "--checkpoints", cps, "--json"},
            &ok);
    QVERIFY(ok);
    WalkExportData d = m_data;
    d.truth.clear();
    d.checkpoints = io::readCheckpoints(cps.toStdString());
    d.metrics = nlohmann::json::parse(json.toStdString());
    ReportOptions opt;
    opt.plan = QImage(200, 200, QImage::Format_RGB32);
    opt.plan.fill(QColor(0xC8, 0xE6, 0xFF));  // a pale blue "plan", 0.05 m/px
    opt.planToLocal = QTransform(0.05, 0, 0, -0.05, -5.0, 8.0);
    const QString path = m_dir.filePath(QStringLiteral("checkpoints.pdf"));
    const ReportResult res = writeReportPdf(path, d, opt);
    QVERIFY2(res.ok, qPrintable(res.message));
    if (qEnvironmentVariableIsSet("FOOTNAV_KEEP_REPORT"))
      QFile::copy(path, qEnvironmentVariable("FOOTNAV_KEEP_REPORT") + QStringLiteral(".cps.pdf"));
    QImage img(QSize(630, 891), QImage::Format_RGB32);
    QPainter p(&img);
    paintReport(p, QRectF(0, 0, 630, 891), 3.0, d, opt);
    p.end();
    int planPixels = 0;
    for (int y = 0; y < 400; ++y) {
      for (int x = 0; x < 320; ++x) {
        const QColor c = img.pixelColor(x, y);
        if (c.blue() > c.red() + 20 && c.blue() > 230) ++planPixels;  // the faded plan
      }
    }
    QVERIFY2(planPixels > 1000, qPrintable(QString::number(planPixels)));
    if (QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty()) return;
    const QString text = run(QStringLiteral("pdftotext"), {path, QStringLiteral("-")}, &ok);
    QVERIFY(ok);
    QVERIFY(text.contains(QStringLiteral("Mean to checkpoints")));
    QVERIFY(text.contains(QStringLiteral("No timed reference")));
    QVERIFY(!text.contains(QStringLiteral("East RMSE")));
  }

  void walkWithoutReference() {
    WalkExportData d = m_data;
    d.truth.clear();
    d.checkpoints.clear();
    d.metrics = nullptr;
    d.counters.clear();
    const QString path = m_dir.filePath(QStringLiteral("bare.pdf"));
    const ReportResult res = writeReportPdf(path, d);
    QVERIFY2(res.ok, qPrintable(res.message));
    QVERIFY(QFile(path).size() > 1000);
    d.tracks[0].rows[10].p.x() = kNaN;  // a diverged sample is skipped, not drawn
    QVERIFY(writeReportPdf(m_dir.filePath(QStringLiteral("nan.pdf")), d).ok);
    const ReportResult empty = writeReportPdf(m_dir.filePath(QStringLiteral("empty.pdf")), {});
    QVERIFY(empty.ok);
  }

  void unwritablePathIsReported() {
    const ReportResult res = writeReportPdf(QStringLiteral("/proc/footnav/r.pdf"), m_data);
    QVERIFY(!res.ok);
    QVERIFY(res.message.contains(QStringLiteral("r.pdf")));
  }
};

QTEST_MAIN(TestExportReport)
#include "tst_export_report.moc"
