// What the window remembers between runs (QSettings; no widgets here):
// recent files, the last port, baud and encoding, the pipeline parameters
// and the window layout. The window and `footnav FILE --export` read them here.
#pragma once

#include "nav/config.hpp"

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

  /// The pipeline parameters the settings dialog saved (defaults when none);
  /// a saved text that does not parse gives the defaults and `error` says why.
  [[nodiscard]] PipelineConfig pipelineConfig(QString* error = nullptr) const;
  void setPipelineConfig(const PipelineConfig& cfg);

  [[nodiscard]] QByteArray windowGeometry() const;
  [[nodiscard]] QByteArray windowState() const;
  void setWindowLayout(const QByteArray& geometry, const QByteArray& state);

 private:
  QSettings m_settings;
};

}  // namespace footnav::app
