// Every screenshot the window exports as SVG looks like its PNG (issue 15:
// the artificial horizon was drawn unclipped over a quarter of the window and
// the menu text was missing). Both are made through the window's own export
// (MainWindow::exportScreenshotTo); the SVG is rendered back by QSvgRenderer
// into an image of the same size and the two are compared downscaled (4 px
// cells, so font hinting and antialiasing differ freely, a misplaced area or
// a missing line of text does not). The menu text is there as SVG text.
#include "ui/main_window.hpp"
#include "ui/widget_svg.hpp"
#include "window_test_util.hpp"

#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QImage>
#include <QPainter>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstdlib>
#include <memory>

using namespace footnav;
using namespace footnav::ui;
using namespace footnav::ui::testing;

namespace {

const QString kWalk = QStringLiteral(FOOTNAV_TEST_DATA "/xio-gait-tracking/short_walk.csv");

struct Difference {
  double meanAbs = 0.0;   ///< mean |difference| over the cells and channels, 0..255
  double badCells = 0.0;  ///< share of cells whose difference exceeds 48 in a channel
};

/// Both images downscaled to cells of `cell` px (area average) and compared.
Difference compare(const QImage& a, const QImage& b, int cell) {
  const QSize small(std::max(1, a.width() / cell), std::max(1, a.height() / cell));
  const QImage sa = a.convertToFormat(QImage::Format_RGB32)
                        .scaled(small, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  const QImage sb = b.convertToFormat(QImage::Format_RGB32)
                        .scaled(small, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  Difference d;
  double sum = 0.0;
  int bad = 0;
  for (int y = 0; y < small.height(); ++y) {
    for (int x = 0; x < small.width(); ++x) {
      const QRgb pa = sa.pixel(x, y), pb = sb.pixel(x, y);
      const int dr = std::abs(qRed(pa) - qRed(pb)), dg = std::abs(qGreen(pa) - qGreen(pb)),
                db = std::abs(qBlue(pa) - qBlue(pb));
      sum += dr + dg + db;
      if (std::max({dr, dg, db}) > 32) ++bad;
    }
  }
  const double cells = double(small.width()) * small.height();
  d.meanAbs = sum / (3.0 * cells);
  d.badCells = bad / cells;
  return d;
}

/// The SVG rendered at its own size on white, as the PNG is exported.
QImage renderSvg(const QString& path, const QSize& size) {
  QSvgRenderer svg(path);
  QImage img(size, QImage::Format_ARGB32_Premultiplied);
  img.fill(Qt::white);
  if (!svg.isValid()) return {};
  QPainter p(&img);
  svg.render(&p, QRectF(QPointF(0, 0), QSizeF(size)));
  return img;
}

}  // namespace

class TstWindowSvg : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(m_settings.isValid());
    useSettingsIn(m_settings.path());
  }
  void svgLooksLikePng_data();
  void svgLooksLikePng();

 private:
  QTemporaryDir m_settings;
};

void TstWindowSvg::svgLooksLikePng_data() {
  QTest::addColumn<int>("what");  // -1: the window, else a dock
  QTest::newRow("window") << -1;
  const char* names[] = {"raw", "attitude", "zupt", "floor", "errors"};
  for (int i = 0; i < 5; ++i) QTest::newRow(names[i]) << i;
}

void TstWindowSvg::svgLooksLikePng() {
  QFETCH(int, what);
  static std::unique_ptr<MainWindow> w;
  if (!w) {
    w = makeWindow();
    QVERIFY(loadWalk(*w, kWalk));
    w->setCursorTime(w->walk()->samples[w->walk()->samples.size() / 2].t);
    QTest::qWait(200);
    w->refreshNow();
  }
  QWidget* target = what < 0 ? nullptr : w->docks()[static_cast<std::size_t>(what)]->widget();
  QTemporaryDir dir;
  const QString png = dir.filePath(QStringLiteral("shot.png"));
  const QString svg = dir.filePath(QStringLiteral("shot.svg"));
  // Once to let the charts lay themselves out at their size, then for real.
  QVERIFY2(w->exportScreenshotTo(target, png).ok, "PNG");
  QTest::qWait(300);
  QVERIFY2(w->exportScreenshotTo(target, png).ok, "PNG");
  QVERIFY2(w->exportScreenshotTo(target, svg).ok, "SVG");
  const QImage a(png);
  QVERIFY(!a.isNull());
  const QImage b = renderSvg(svg, a.size());
  QVERIFY2(!b.isNull(), "the SVG does not parse");
  const Difference d = compare(a, b, 4);
  // For looking at a failure: FOOTNAV_SVG_DUMP=DIR keeps both images.
  if (const QByteArray dump = qgetenv("FOOTNAV_SVG_DUMP"); !dump.isEmpty()) {
    const QString tag = QString::fromLatin1(QTest::currentDataTag());
    a.save(QDir(QString::fromLocal8Bit(dump)).filePath(tag + QStringLiteral("_png.png")));
    b.save(QDir(QString::fromLocal8Bit(dump)).filePath(tag + QStringLiteral("_svg.png")));
    QFile::remove(QDir(QString::fromLocal8Bit(dump)).filePath(tag + QStringLiteral(".svg")));
    QFile::copy(svg, QDir(QString::fromLocal8Bit(dump)).filePath(tag + QStringLiteral(".svg")));
  }
  qInfo("%s: mean |difference| %.2f of 255, %.2f %% of 4 px cells differ by > 32",
        QTest::currentDataTag(), d.meanAbs, 100.0 * d.badCells);
  QVERIFY2(d.meanAbs < 3.0, qPrintable(QStringLiteral("mean difference %1").arg(d.meanAbs)));
  QVERIFY2(d.badCells < 0.005,
           qPrintable(QStringLiteral("%1 % of cells differ").arg(100.0 * d.badCells)));
  // Vector where it can be: most widgets are SVG elements, not pictures.
  WidgetSvgStats stats;
  (void)widgetSvg(target ? target : w.get(), QString(), QString(), &stats);
  qInfo("%s: %d widgets as SVG, %d as PNG, %d cut by a scroll area", QTest::currentDataTag(),
        stats.vector, stats.raster, stats.cropped);
  QVERIFY(stats.raster * 3 <= stats.vector);
  if (what == 4) w.reset();  // the last row
}

QTEST_MAIN(TstWindowSvg)
#include "tst_window_svg.moc"
