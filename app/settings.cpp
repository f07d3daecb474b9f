#include "app/settings.hpp"

#include "nav/config_json.hpp"

#include <QFileInfo>

#include <nlohmann/json.hpp>

#include <exception>
#include <limits>

namespace footnav::app {

namespace {
const QString kRecent = QStringLiteral("recentFiles");
const QString kPort = QStringLiteral("link/port");
const QString kBaud = QStringLiteral("link/baud");
const QString kEncoding = QStringLiteral("link/encoding");
const QString kStartRate = QStringLiteral("link/startRateHz");
const QString kXImu3Rate = QStringLiteral("link/ximu3/inertialHz");
const QString kXImu3MagRate = QStringLiteral("link/ximu3/magnetometerHz");
const QString kXImu3Binary = QStringLiteral("link/ximu3/binary");
const QString kXImu3Configure = QStringLiteral("link/ximu3/configure");
const QString kXImu3AccelRange = QStringLiteral("link/ximu3/accelRangeG");
const QString kGeometry = QStringLiteral("window/geometry");
const QString kState = QStringLiteral("window/state");
const QString kConfig = QStringLiteral("pipeline/config");
}  // namespace

PipelineConfig AppSettings::pipelineConfig(QString* error) const {
  const QString text = m_settings.value(kConfig).toString();
  if (text.isEmpty()) return PipelineConfig{};
  try {
    return configFromJson(nlohmann::json::parse(text.toStdString()));
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return PipelineConfig{};
  }
}

void AppSettings::setPipelineConfig(const PipelineConfig& cfg) {
  m_settings.setValue(kConfig, QString::fromStdString(toJson(cfg).dump()));
}

AppSettings::AppSettings() : m_settings(QStringLiteral("footnav"), QStringLiteral("footnav")) {}

QStringList AppSettings::recentFiles() const { return m_settings.value(kRecent).toStringList(); }

void AppSettings::addRecentFile(const QString& path) {
  const QString abs = QFileInfo(path).absoluteFilePath();
  QStringList list = recentFiles();
  list.removeAll(abs);
  list.prepend(abs);
  while (list.size() > kMaxRecent) list.removeLast();
  m_settings.setValue(kRecent, list);
}

void AppSettings::removeRecentFile(const QString& path) {
  QStringList list = recentFiles();
  list.removeAll(path);
  m_settings.setValue(kRecent, list);
}

QString AppSettings::lastPort() const { return m_settings.value(kPort).toString(); }
void AppSettings::setLastPort(const QString& port) { m_settings.setValue(kPort, port); }
qint32 AppSettings::lastBaud() const { return m_settings.value(kBaud, 921600).toInt(); }
void AppSettings::setLastBaud(qint32 baud) { m_settings.setValue(kBaud, baud); }
QString AppSettings::lastEncoding() const {
  return m_settings.value(kEncoding, QStringLiteral("auto")).toString();
}
void AppSettings::setLastEncoding(const QString& e) { m_settings.setValue(kEncoding, e); }

LinkSettings AppSettings::linkSettings() const {
  const LinkSettings d;
  LinkSettings s;
  bool ok = false;
  const uint rate = m_settings.value(kStartRate, int(d.startRateHz)).toUInt(&ok);
  s.startRateHz = ok && rate <= std::numeric_limits<std::uint16_t>::max()
                      ? static_cast<std::uint16_t>(rate)
                      : d.startRateHz;
  s.xImu3.inertialHz = m_settings.value(kXImu3Rate, d.xImu3.inertialHz).toInt();
  s.xImu3.magnetometerHz = m_settings.value(kXImu3MagRate, d.xImu3.magnetometerHz).toInt();
  s.xImu3.binary = m_settings.value(kXImu3Binary, d.xImu3.binary).toBool();
  s.xImu3.configure = m_settings.value(kXImu3Configure, d.xImu3.configure).toBool();
  s.xImu3.accelRangeG = m_settings.value(kXImu3AccelRange, d.xImu3.accelRangeG).toDouble();
  if (!s.xImu3.validate().isEmpty()) s.xImu3 = d.xImu3;  // edited by hand: not sent to a device
  return s;
}

void AppSettings::setLinkSettings(const LinkSettings& s) {
  m_settings.setValue(kStartRate, int(s.startRateHz));
  m_settings.setValue(kXImu3Rate, s.xImu3.inertialHz);
  m_settings.setValue(kXImu3MagRate, s.xImu3.magnetometerHz);
  m_settings.setValue(kXImu3Binary, s.xImu3.binary);
  m_settings.setValue(kXImu3Configure, s.xImu3.configure);
  m_settings.setValue(kXImu3AccelRange, s.xImu3.accelRangeG);
}

QByteArray AppSettings::windowGeometry() const { return m_settings.value(kGeometry).toByteArray(); }
QByteArray AppSettings::windowState() const { return m_settings.value(kState).toByteArray(); }
void AppSettings::setWindowLayout(const QByteArray& geometry, const QByteArray& state) {
  m_settings.setValue(kGeometry, geometry);
  m_settings.setValue(kState, state);
}

}  // namespace footnav::app
