// What the window tests share: a window without serial ports, a walk loaded
// and waited for, an export waited for, XML elements counted, the settings in
// a temporary folder.
#pragma once

#include "ui/main_window.hpp"

#include <QFile>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QString>
#include <QXmlStreamReader>

#include <functional>
#include <memory>
#include <utility>

namespace footnav::ui::testing {

inline QList<link::PortInfo> noPorts() { return {}; }

/// QSettings (and QStandardPaths) of the test in `dir`, never the user's.
inline void useSettingsIn(const QString& dir) {
  QStandardPaths::setTestModeEnabled(true);
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir);
}

/// A shown 1400x900 window without serial ports.
inline std::unique_ptr<MainWindow> makeWindow() {
  auto w = std::make_unique<MainWindow>(app::defaultSourceFactory(), noPorts);
  w->resize(1400, 900);
  w->show();
  return w;
}

/// Opens `path` and waits until it is loaded and processed.
inline bool loadWalk(MainWindow& w, const QString& path) {
  QSignalSpy loaded(&w, &MainWindow::loadFinished);
  w.openFile(path);
  if (!loaded.wait(60000) || !loaded.at(0).at(0).toBool()) return false;
  w.refreshNow();
  return true;
}

/// Runs an export and returns (ok, message) of exportFinished.
inline std::pair<bool, QString> waitExport(MainWindow& w, const std::function<void()>& start) {
  QSignalSpy done(&w, &MainWindow::exportFinished);
  start();
  if (done.isEmpty() && !done.wait(30000)) return {false, QStringLiteral("timeout")};
  return {done.at(0).at(0).toBool(), done.at(0).at(1).toString()};
}

/// Elements named `name` in an XML document, or -1 when it does not parse.
inline int xmlCount(const QString& path, const QString& name) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return -1;
  QXmlStreamReader xml(&f);
  int n = 0;
  while (!xml.atEnd()) {
    if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == name) ++n;
  }
  return xml.hasError() ? -1 : n;
}

}  // namespace footnav::ui::testing
