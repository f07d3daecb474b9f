// Screenshot export (issue 6): a paint callback written as PNG (loads back
// with QImage at the pixel ratio, the drawn pixels where they were drawn)
// and as SVG (parses with QXmlStreamReader, the svg namespace, the shapes).
#include "app/export/image_export.hpp"

#include <QFile>
#include <QImage>
#include <QPainter>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

using namespace footnav::app;

namespace {

void scene(QPainter& p) {
  p.fillRect(QRect(10, 10, 40, 20), QColor(0x2F, 0x7E, 0xD8));
  p.setPen(QPen(Qt::black, 2));
  p.drawLine(0, 90, 199, 90);
  p.drawText(QPointF(60, 50), QStringLiteral("footnav"));
}

}  // namespace

class TestExportImage : public QObject {
  Q_OBJECT

 private slots:
  void pngLoadsBack() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("panel.png"));
    ImageExportOptions opt;
    opt.pixelRatio = 2.0;
    const ImageExportResult res = exportImage(path, QSize(200, 100), scene, opt);
    QVERIFY2(res.ok, qPrintable(res.message));
    QImage img;
    QVERIFY(img.load(path, "PNG"));
    QCOMPARE(img.size(), QSize(400, 200));
    QCOMPARE(img.pixelColor(60, 40).rgb(), QColor(0x2F, 0x7E, 0xD8).rgb());  // inside the box
    QCOMPARE(img.pixelColor(300, 20).rgb(), QColor(Qt::white).rgb());        // background
  }

  void svgParses() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("window.SVG"));
    ImageExportOptions opt;
    opt.title = QStringLiteral("footnav window");
    const ImageExportResult res = exportImage(path, QSize(200, 100), scene, opt);
    QVERIFY2(res.ok, qPrintable(res.message));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QXmlStreamReader r(&f);
    QString root, ns, title;
    int shapes = 0;
    while (!r.atEnd()) {
      r.readNext();
      if (!r.isStartElement()) continue;
      if (root.isEmpty()) {
        root = r.name().toString();
        ns = r.namespaceUri().toString();
        QCOMPARE(r.attributes().value("viewBox").toString(), QStringLiteral("0 0 200 100"));
      }
      if (r.name() == QLatin1String("title")) title = r.readElementText();
      if (r.name() == QLatin1String("path") || r.name() == QLatin1String("polyline") ||
          r.name() == QLatin1String("rect") || r.name() == QLatin1String("text"))
        ++shapes;
    }
    QVERIFY2(!r.hasError(), qPrintable(r.errorString()));
    QCOMPARE(root, QStringLiteral("svg"));
    QCOMPARE(ns, QStringLiteral("http://www.w3.org/2000/svg"));
    QCOMPARE(title, QStringLiteral("footnav window"));
    QVERIFY(shapes >= 3);
  }

  void badRequestsAreExplained() {
    QTemporaryDir dir;
    ImageExportResult res =
        exportImage(dir.filePath(QStringLiteral("x.bmp")), QSize(10, 10), scene);
    QVERIFY(!res.ok);
    QVERIFY(res.message.contains(QStringLiteral(".png")));
    res = exportImage(dir.filePath(QStringLiteral("x.png")), QSize(0, 10), scene);
    QVERIFY(!res.ok);
    res = exportImage(QStringLiteral("/proc/footnav/x.png"), QSize(10, 10), scene);
    QVERIFY(!res.ok);
    QVERIFY(res.message.contains(QStringLiteral("x.png")));
    QVERIFY(!imageFormatForPath(QStringLiteral("a.jpg")));
    QCOMPARE(imageFormatForPath(QStringLiteral("a.Png")), std::optional(ImageFormat::Png));
  }
};

QTEST_MAIN(TestExportImage)
#include "tst_export_image.moc"
