// What the window remembers between runs (QSettings; no widgets here):
// recent files, the last port, baud and encoding, and the window layout.
// The sensor-analysis and tuning issues add the parameters and floor plans.
#pragma once

#include <QByteArray>
#include <QSettings>
#include <QString>
#include <QStringList>

namespace footnav::app {

class AppSettings {
 public:
  static constexpr int kMaxRecent = 10;

  AppSettings();

  [[nodiscard]] QStringList recentFiles() const;
  /// Moves `path` to the front (absolute), keeps at most kMaxRecent.
  void addRecentFile(const QString& path);
  void removeRecentFile(const QString& path);

  [[nodiscard]] QString lastPort() const;
  void setLastPort(const QString& port);
  [[nodiscard]] qint32 lastBaud() const;
  void setLastBaud(qint32 baud);
  [[nodiscard]] QString lastEncoding() const;
  void setLastEncoding(const QString& encoding);

  [[nodiscard]] QByteArray windowGeometry() const;
  [[nodiscard]] QByteArray windowState() const;
  void setWindowLayout(const QByteArray& geometry, const QByteArray& state);

 private:
  QSettings m_settings;
};

}  // namespace footnav::app
