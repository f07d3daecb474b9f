// The floor plan's track raster (ui/track_raster.hpp) against what it
// replaced: QPainter's antialiased polyline with round caps and joins. The
// same polylines drawn both ways must give the same picture to within the
// antialiasing of the edges (no pixel far off, the same amount of ink), and
// runs combine as separate QPainter strokes blend. The layer's record of
// what it shows (ui/pixel_sets.hpp) answers as the hash set it replaced.
#include "ui/pixel_sets.hpp"
#include "ui/track_raster.hpp"

#include <QImage>
#include <QPainter>
#include <QPolygonF>
#include <QtTest>

#include <cmath>
#include <random>
#include <unordered_set>

using footnav::ui::TrackRaster;

namespace {

const QColor kBackground(0xFA, 0xFA, 0xF8);

QImage blank(int w, int h) {
  QImage img(w, h, QImage::Format_ARGB32_Premultiplied);
  img.fill(kBackground);
  return img;
}

/// A walk-like polyline: a spiral of short steps with a few sharp turns.
QPolygonF walkLike() {
  QPolygonF poly;
  for (int i = 0; i < 900; ++i) {
    const double a = i * 0.05;
    const double r = 20 + i * 0.08;
    QPointF p(100 + r * std::cos(a), 100 + r * std::sin(a));
    if (i % 150 == 75) p += QPointF(9, -7);  // a kink
    poly.append(p);
  }
  return poly;
}

struct Comparison {
  int maxDiff = 0;
  int over32 = 0;       // pixels more than 32 levels apart (any channel)
  double inkRatio = 0;  // raster ink / QPainter ink (distance from the background)
};

Comparison compare(const QImage& a, const QImage& b) {
  Comparison c;
  double inkA = 0, inkB = 0;
  for (int y = 0; y < a.height(); ++y) {
    const auto* pa = reinterpret_cast<const QRgb*>(a.constScanLine(y));
    const auto* pb = reinterpret_cast<const QRgb*>(b.constScanLine(y));
    for (int x = 0; x < a.width(); ++x) {
      const int d =
          std::max({std::abs(qRed(pa[x]) - qRed(pb[x])), std::abs(qGreen(pa[x]) - qGreen(pb[x])),
                    std::abs(qBlue(pa[x]) - qBlue(pb[x]))});
      c.maxDiff = std::max(c.maxDiff, d);
      if (d > 32) ++c.over32;
      inkA +=
          std::abs(qRed(pa[x]) - kBackground.red()) + std::abs(qBlue(pa[x]) - kBackground.blue());
      inkB +=
          std::abs(qRed(pb[x]) - kBackground.red()) + std::abs(qBlue(pb[x]) - kBackground.blue());
    }
  }
  c.inkRatio = inkB / inkA;
  return c;
}

QImage byPainter(const QPolygonF& poly, double width, const QColor& color, int w, int h) {
  QImage img = blank(w, h);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing, true);
  QPen pen(color, width);
  pen.setJoinStyle(Qt::RoundJoin);
  pen.setCapStyle(Qt::RoundCap);
  p.setPen(pen);
  p.drawPolyline(poly);
  return img;
}

QImage byRaster(const QPolygonF& poly, double width, const QColor& color, int w, int h) {
  QImage img = blank(w, h);
  TrackRaster r;
  r.begin(&img);
  for (qsizetype i = 1; i < poly.size(); ++i) r.segment(poly[i - 1], poly[i], width);
  r.flush(color);
  return img;
}

}  // namespace

class TestTrackRaster : public QObject {
  Q_OBJECT

 private slots:
  void looksLikeQPainterRoundPolyline() {
    for (const double width : {1.8, 2.4, 4.8}) {
      const QColor color(0xE0, 0x6C, 0x1F);
      const QPolygonF poly = walkLike();
      const QImage a = byPainter(poly, width, color, 240, 220);
      const QImage b = byRaster(poly, width, color, 240, 220);
      const Comparison c = compare(a, b);
      qInfo("width %.1f: max diff %d, %d pixels over 32 levels, ink ratio %.3f", width, c.maxDiff,
            c.over32, c.inkRatio);
      // Only edge pixels differ, and by a fraction of their coverage (the
      // few beyond 32 levels: QPainter's own notches on the arcs, and the
      // kinks, where a run's capsules take the larger coverage, not the union).
      QVERIFY2(c.over32 < 100, qPrintable(QString::number(c.over32)));
      QVERIFY2(c.maxDiff < 110, qPrintable(QString::number(c.maxDiff)));
      QVERIFY2(std::abs(c.inkRatio - 1.0) < 0.03, qPrintable(QString::number(c.inkRatio)));
    }
  }

  void centreOfAThickLineIsTheColour() {
    QImage img = blank(40, 20);
    TrackRaster r;
    r.begin(&img);
    r.segment(QPointF(5, 10), QPointF(35, 10), 2.4);
    r.flush(QColor(0x1E, 0xA0, 0x5A));
    QCOMPARE(QColor(img.pixel(20, 9)), QColor(0x1E, 0xA0, 0x5A));  // covers [8.8, 11.2]
    QCOMPARE(QColor(img.pixel(20, 10)), QColor(0x1E, 0xA0, 0x5A));
    QCOMPARE(QColor(img.pixel(20, 5)), kBackground);
    QCOMPARE(QColor(img.pixel(1, 10)), kBackground);   // past the round cap
    QVERIFY(QColor(img.pixel(4, 10)) != kBackground);  // the cap itself
    QVERIFY(r.lastBlended() > 60);
  }

  void runsCombineAsSeparateStrokes() {
    // Two parallel lines whose edges share a row of pixels: one QPainter
    // stroke each blends that row twice; so must two runs.
    const QColor color(0x2F, 0x7E, 0xD8);
    QImage a = blank(40, 20);
    {
      QPainter p(&a);
      p.setRenderHint(QPainter::Antialiasing, true);
      QPen pen(color, 1.8);
      pen.setCapStyle(Qt::RoundCap);
      p.setPen(pen);
      p.drawLine(QPointF(5, 8.0), QPointF(35, 8.0));
      p.drawLine(QPointF(5, 9.5), QPointF(35, 9.5));
    }
    QImage b = blank(40, 20);
    TrackRaster r;
    r.begin(&b);
    r.segment(QPointF(5, 8.0), QPointF(35, 8.0), 1.8);
    r.endRun();
    r.segment(QPointF(5, 9.5), QPointF(35, 9.5), 1.8);
    r.flush(color);
    for (int y = 6; y <= 12; ++y) {
      const QColor pa(a.pixel(20, y)), pb(b.pixel(20, y));
      QVERIFY2(std::abs(pa.red() - pb.red()) <= 3 && std::abs(pa.blue() - pb.blue()) <= 3,
               qPrintable(QStringLiteral("row %1: %2 vs %3").arg(y).arg(pa.name(), pb.name())));
    }
  }

  void discLooksLikeQPainterEllipse() {
    // Footfalls: a translucent fill and an opaque 1 px outline, at many
    // sub-pixel positions, over a track and over the background.
    for (const double r : {2.4, 3.2}) {
      const QColor pen = QColor(0x1E, 0xA0, 0x5A).darker(130);
      QColor fill(0x1E, 0xA0, 0x5A);
      fill.setAlpha(170);
      QImage a = blank(200, 60), b = blank(200, 60);
      for (QImage* img : {&a, &b}) {
        QPainter p(img);
        p.fillRect(QRectF(0, 28, 200, 4), QColor(0xE0, 0x6C, 0x1F));  // something under them
      }
      QPainter p(&a);
      p.setRenderHint(QPainter::Antialiasing, true);
      p.setPen(QPen(pen, 1.0));
      p.setBrush(fill);
      TrackRaster raster;
      raster.begin(&b);
      for (int i = 0; i < 16; ++i) {
        const QPointF c(8 + 12 * i + 0.13 * i, 20 + 0.37 * (i % 7) + (i % 2) * 10);
        p.drawEllipse(c, r, r);
        raster.disc(c, r, fill, pen, 1.0);
      }
      p.end();
      const Comparison c = compare(a, b);
      qInfo("radius %.1f: max diff %d, %d pixels over 32 levels, ink ratio %.3f", r, c.maxDiff,
            c.over32, c.inkRatio);
      // Edge pixels differ by where in its quarter pixel a disc is.
      QVERIFY2(c.over32 < 60, qPrintable(QString::number(c.over32)));
      QVERIFY2(std::abs(c.inkRatio - 1.0) < 0.02, qPrintable(QString::number(c.inkRatio)));
    }
  }

  void pixelSetsAnswerAsAHashSetOfUndirectedSteps() {
    footnav::ui::PixelSets sets;
    sets.reset(60, 40);
    std::unordered_set<std::uint64_t> steps, dots;
    auto key = [](int x, int y) {
      return (std::uint64_t{static_cast<std::uint32_t>(x + 1000)} << 32) |
             static_cast<std::uint32_t>(y + 1000);
    };
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> pos(-5, 64), step(-3, 3);
    int x = 10, y = 10;
    for (int i = 0; i < 20000; ++i) {
      int nx = x + step(rng), ny = y + step(rng);
      if (i % 50 == 0) {  // a jump, sometimes off the layer
        nx = pos(rng);
        ny = pos(rng);
      }
      if (nx == x && ny == y) continue;
      const std::uint64_t a = key(x, y), b = key(nx, ny);
      const std::uint64_t undirected = std::min(a, b) * 1000003 + std::max(a, b);
      QCOMPARE(sets.insertStep(x, y, nx, ny, undirected), steps.insert(undirected).second);
      QCOMPARE(sets.insertDot(nx, ny, b), dots.insert(b).second);
      x = nx;
      y = ny;
    }
    sets.reset(60, 40);  // the same size: only the rows written are cleared, and all are
    QVERIFY(sets.insertStep(1, 1, 2, 2, 7));
    QVERIFY(!sets.insertStep(2, 2, 1, 1, 7));  // the same step, either way
    QVERIFY(sets.insertDot(59, 39, 8));
    QVERIFY(sets.insertStep(30, 20, 31, 20, 9));
    sets.reset(60, 40);
    QVERIFY(sets.insertStep(1, 1, 2, 2, 7));
    QVERIFY(sets.insertDot(59, 39, 8));
    QVERIFY(sets.insertStep(31, 20, 30, 20, 9));
  }

  void offImageAndDegenerateSegmentsAreSafe() {
    QImage img = blank(30, 30);
    TrackRaster r;
    r.begin(&img);
    r.segment(QPointF(-1e9, -1e9), QPointF(1e9, 1e9), 2.4);  // crosses the image
    r.segment(QPointF(-50, 5), QPointF(-40, 5), 2.4);        // left of it
    r.segment(QPointF(15, 15), QPointF(15, 15), 2.4);        // a dot
    r.segment(QPointF(NAN, 3), QPointF(4, 4), 2.4);          // ignored
    r.flush(Qt::black);
    QVERIFY(QColor(img.pixel(15, 15)) != kBackground);
    QVERIFY(QColor(img.pixel(5, 5)) != kBackground);
    QCOMPARE(QColor(img.pixel(25, 3)), kBackground);
  }
};

QTEST_MAIN(TestTrackRaster)
#include "tst_track_raster.moc"
