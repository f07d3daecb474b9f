#include "app/export/image_export.hpp"

#include <QBuffer>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>

#include <cmath>

namespace footnav::app {
namespace {

class ImageText {
  Q_DECLARE_TR_FUNCTIONS(ImageText)
};

bool writeAtomically(const QString& path, const QByteArray& bytes, QString* error) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
    *error = f.errorString();
    return false;
  }
  return true;
}

}  // namespace

std::optional<ImageFormat> imageFormatForPath(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == QLatin1String("png")) return ImageFormat::Png;
  if (suffix == QLatin1String("svg")) return ImageFormat::Svg;
  return std::nullopt;
}

ImageExportResult exportImage(const QString& path, const QSize& size, const PaintCallback& paint,
                              const ImageExportOptions& options) {
  ImageExportResult res;
  const QString shown = QDir::toNativeSeparators(path);
  const auto format = options.format ? options.format : imageFormatForPath(path);
  if (!format) {
    res.message = ImageText::tr("%1: choose a file name ending in .png or .svg.").arg(shown);
    return res;
  }
  if (size.isEmpty() || !paint) {
    res.message = ImageText::tr("There is nothing to export: the panel has no size.");
    return res;
  }
  QByteArray bytes;
  if (*format == ImageFormat::Png) {
    const double ratio = options.pixelRatio > 0.0 ? options.pixelRatio : 1.0;
    QImage img(QSize(static_cast<int>(std::ceil(size.width() * ratio)),
                     static_cast<int>(std::ceil(size.height() * ratio))),
               QImage::Format_ARGB32_Premultiplied);
    if (img.isNull()) {
      res.message = ImageText::tr("The image of %1 x %2 pixels is too large to make.")
                        .arg(size.width() * ratio)
                        .arg(size.height() * ratio);
      return res;
    }
    img.setDevicePixelRatio(ratio);
    img.fill(options.background);
    {
      QPainter p(&img);
      p.setRenderHint(QPainter::Antialiasing);
      paint(p);
    }
    QBuffer buf(&bytes);
    buf.open(QIODevice::WriteOnly);
    if (!img.save(&buf, "PNG")) {
      res.message = ImageText::tr("%1: the PNG could not be encoded.").arg(shown);
      return res;
    }
  } else {
    QBuffer buf(&bytes);
    buf.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&buf);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setTitle(options.title);
    svg.setDescription(options.description);
    {
      QPainter p(&svg);
      p.setRenderHint(QPainter::Antialiasing);
      if (options.background.alpha() > 0) p.fillRect(QRect(QPoint(0, 0), size), options.background);
      paint(p);
    }
  }
  QString error;
  if (!writeAtomically(path, bytes, &error)) {
    res.message = ImageText::tr("Could not write %1: %2.").arg(shown, error);
    return res;
  }
  res.ok = true;
  res.message = ImageText::tr("Saved %1.").arg(shown);
  return res;
}

}  // namespace footnav::app
