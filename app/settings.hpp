// What the window remembers between runs (QSettings; no widgets here):
// recent files, the last port, baud and encoding, the link settings, the
// pipeline parameters and the window layout. The window and `footnav FILE --export` read them here.
#pragma once

#include "app/link/ximu3_host.hpp"
#include "nav/config.hpp"

#include <QByteArray>
#include <QSettings>
#include <QString>
#include <QStringList>

#include <cstdint>

namespace footnav::app {

/// What the window's "Link settings" dialog sets, footnav-cli record / live's
/// --start-rate and --ximu3-* options (link::LinkOptions): put into the
/// SourceSpec at the next connect.
struct LinkSettings {
  /// The FNB1 start command's rate when the Commands menu sends it (0 = the module's default).
  std::uint16_t startRateHz = 0;
  link::XImu3Settings xImu3;  ///< what to set on an x-IMU3 on connect

  friend bool operator==(const LinkSettings& a, const LinkSettings& b) {
    return a.startRateHz == b.startRateHz && a.xImu3.inertialHz == b.xImu3.inertialHz &&
           a.xImu3.magnetometerHz == b.xImu3.magnetometerHz && a.xImu3.binary == b.xImu3.binary &&
           a.xImu3.configure == b.xImu3.configure && a.xImu3.accelRangeG == b.xImu3.accelRangeG;
  }
};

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
  /// The link settings saved (LinkSettings' defaults for a key not saved, or
  /// a saved x-IMU3 value XImu3Settings::validate refuses).
  [[nodiscard]] LinkSettings linkSettings() const;
  void setLinkSettings(const LinkSettings& s);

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
