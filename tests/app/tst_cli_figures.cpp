// footnav-cli figures end to end (issue 17): the paper's route simulated with the
// paper's noise gives every one of Figures 8-17 and Tables 2-4 as images of the
// stated size; Table 4 equals `process --json`, Tables 2-3 equal `analyze --json`;
// a real walk without magnetometer or still recording says which it cannot make.
#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_run.hpp"

#include <cmath>

class TestCliFigures : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;

  using Run = footnav::testing::CliRun;
  static Run cli(const QStringList& args) { return footnav::testing::runCli(args); }

  QString path(const QString& name) const { return m_dir.filePath(name); }
  static QString data(const QString& rel) { return QStringLiteral(FOOTNAV_TEST_DATA "/") + rel; }

  /// CSV rows, each split on commas (the tables hold no quoted cells).
  static QList<QStringList> readCsv(const QString& file) {
    QFile f(file);
    QList<QStringList> rows;
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) return rows;
    while (!f.atEnd()) {
      const QString line = QString::fromUtf8(f.readLine()).trimmed();
      if (!line.isEmpty()) rows << line.split(',');
    }
    return rows;
  }

  /// A real picture: loads, has the size asked for, and is not one flat colour.
  static void checkImage(const QString& file, QSize size) {
    QImage img(file);
    QVERIFY2(!img.isNull(), qPrintable(file));
    QCOMPARE(img.size(), size);
    QSet<QRgb> colours;
    for (int y = 0; y < img.height(); y += 7) {
      for (int x = 0; x < img.width(); x += 7) colours.insert(img.pixel(x, y));
    }
    QVERIFY2(colours.size() > 20, qPrintable(file));
  }

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    QCOMPARE(cli({"simulate", "--route", "paper", "--out", path("walk.csv"), "--truth",
                  path("truth.csv"), "--seed", "3"})
                 .code,
             0);
    // A still recording: the simulator's still start (400 s), cut before the walk.
    QCOMPARE(cli({"simulate", "--route", "paper", "--out", path("long.csv"), "--truth",
                  path("long_truth.csv"), "--seed", "5", "--duration-still", "400"})
                 .code,
             0);
    QFile in(path("long.csv")), out(path("still.csv"));
    QVERIFY(in.open(QIODevice::ReadOnly | QIODevice::Text));
    QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Text));
    while (!in.atEnd()) {
      const QByteArray line = in.readLine();
      if (line.startsWith('#') || line.startsWith("t,") || line.split(',').first().toDouble() < 395)
        out.write(line);
    }
  }

  void paperRouteGivesEveryFigure() {
    const Run r = cli({"figures", path("walk.csv"), "--truth", path("truth.csv"), "--still",
                       path("still.csv"), "--out", path("all"), "--size", "900x600"});
    QCOMPARE(r.code, 0);
    QVERIFY2(!r.out.contains("not made"), r.out.constData());
    for (int n = 8; n <= 17; ++n) {
      checkImage(path(QStringLiteral("all/fig%1.png").arg(n, 2, 10, QLatin1Char('0'))),
                 QSize(900, 600));
    }
    for (const char* f : {"table2.csv", "table3.csv", "table4.csv", "README.txt"}) {
      QVERIFY2(QFileInfo(path(QStringLiteral("all/") + f)).size() > 0, f);
    }
    QFile pdf(path("all/paper_figures.pdf"));
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    const QByteArray bytes = pdf.readAll();
    QVERIFY(bytes.startsWith("%PDF"));
    // 10 figures, 3 tables and the closing page.
    QCOMPARE(bytes.count("/Type /Page\n") + bytes.count("/Type /Page "), 14);
  }

  void table4EqualsProcessJson() {
    const Run p = cli({"process", path("walk.csv"), "--truth", path("truth.csv"), "--json"});
    QCOMPARE(p.code, 0);
    const QJsonObject filters = QJsonDocument::fromJson(p.out).object()["filters"].toObject();
    const auto rows = readCsv(path("all/table4.csv"));
    QCOMPARE(rows.size(), 6);  // header + min, max, rmse, residual rate, confidence
    const QStringList head = rows[0];
    QCOMPARE(head.size(), 7);  // metric + 3 filters x 2 axes
    int compared = 0;
    for (int r = 1; r < rows.size(); ++r) {
      for (int c = 1; c < head.size(); ++c) {
        const QStringList fa = head[c].split('_');  // e.g. oekf_east
        const double want =
            filters[fa[0]].toObject()["error"].toObject()[fa[1]].toObject()[rows[r][0]].toDouble();
        QCOMPARE(rows[r][c].toDouble(), want);
        ++compared;
      }
    }
    QCOMPARE(compared, 30);
  }

  void tables23EqualAnalyzeJson() {
    const Run a = cli({"analyze", path("still.csv"), "--json"});
    QCOMPARE(a.code, 0);
    const QJsonObject axes = QJsonDocument::fromJson(a.out).object()["axes"].toObject();
    int compared = 0, resolved = 0;
    for (const char* t : {"table2.csv", "table3.csv"}) {
      const auto rows = readCsv(path(QStringLiteral("all/") + t));
      QVERIFY(rows.size() >= 4);
      for (int r = 1; r < rows.size(); ++r) {
        for (int c = 3; c < rows[0].size(); ++c) {
          const QJsonValue want = axes[rows[0][c]].toObject()[rows[r][0]];
          QVERIFY2(want.isDouble() || want.isNull(), qPrintable(rows[r][0]));
          if (want.isNull()) {
            QVERIFY(rows[r].value(c).isEmpty());
          } else {
            const double got = rows[r][c].toDouble();
            QVERIFY2(std::abs(got - want.toDouble()) <= 1e-12 * std::abs(want.toDouble()),
                     qPrintable(rows[r][0] + " " + rows[0][c]));
            ++resolved;
          }
          ++compared;
        }
      }
    }
    QCOMPARE(compared, 24);  // 4 accelerometer and 4 gyroscope terms x 3 axes
    QVERIFY(resolved >= 6);  // 395 s at rest: at least the white-noise term of every axis
  }

  void svgAndPdfFormats() {
    for (const char* fmt : {"svg", "pdf"}) {
      const Run r = cli({"figures", path("walk.csv"), "--truth", path("truth.csv"), "--out",
                         path(fmt), "--format", fmt});
      QCOMPARE(r.code, 0);
      QFile f(path(QStringLiteral("%1/fig15.%1").arg(fmt)));
      QVERIFY(f.open(QIODevice::ReadOnly));
      const QByteArray head = f.read(200);
      QVERIFY(head.contains(fmt[0] == 's' ? "<svg" : "%PDF"));
    }
  }

  void realWalkSaysWhatItCannotMake() {
    const Run r = cli({"figures", data("ucr-constrained-zupt-fgo/imuMeasLeft.csv"), "--truth",
                       data("ucr-constrained-zupt-fgo/positionGt.csv"), "--out", path("ucr"),
                       "--size", "800x500"});
    QCOMPARE(r.code, 0);
    QVERIFY(r.out.contains("not made: Figures 8-9, Tables 2-3"));
    QVERIFY(r.out.contains("no magnetometer"));
    QVERIFY(!QFile::exists(path("ucr/fig08.png")));
    for (int n = 10; n <= 17; ++n) {
      checkImage(path(QStringLiteral("ucr/fig%1.png").arg(n, 2, 10, QLatin1Char('0'))),
                 QSize(800, 500));
    }
    QFile readme(path("ucr/README.txt"));
    QVERIFY(readme.open(QIODevice::ReadOnly));
    QVERIFY(readme.readAll().contains("no still recording (--still) was given"));
  }

  void noTruthNoErrorFigures() {
    const Run r = cli({"figures", path("walk.csv"), "--out", path("notruth")});
    QCOMPARE(r.code, 0);
    QVERIFY(r.out.contains("not made: Figures 16-17 and Table 4"));
    QVERIFY(!QFile::exists(path("notruth/fig16.png")));
    QVERIFY(!QFile::exists(path("notruth/table4.csv")));
    QVERIFY(QFile::exists(path("notruth/fig15.png")));
  }

  void stillRecordingGivesTables23() {
    const Run r = cli({"figures", path("still.csv"), "--out", path("still")});
    QCOMPARE(r.code, 0);
    QVERIFY(QFile::exists(path("still/fig08.png")));
    QVERIFY(QFile::exists(path("still/fig09.png")));
    QVERIFY(QFile::exists(path("still/table2.csv")));
    QVERIFY(QFile::exists(path("still/table3.csv")));
    QVERIFY(r.out.contains("a recording at rest"));
  }

  void badUsage() {
    QCOMPARE(cli({"figures", path("walk.csv")}).code, 2);  // no --out
    QCOMPARE(cli({"figures", path("walk.csv"), "--out", path("x"), "--format", "gif"}).code, 2);
    QCOMPARE(cli({"figures", path("missing.csv"), "--out", path("x")}).code, 3);
  }
};

QTEST_GUILESS_MAIN(TestCliFigures)
#include "tst_cli_figures.moc"
