#include "app/settings.hpp"

#include "nav/config_json.hpp"

#include <QFileInfo>

#include <nlohmann/json.hpp>

#include <exception>

namespace footnav::app {

namespace {
const QString kRecent = QStringLiteral("recentFiles");
const QString kPort = QStringLiteral("link/port");
const QString kBaud = QStringLiteral("link/baud");
const QString kEncoding = QStringLiteral("link/encoding");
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

QByteArray AppSettings::windowGeometry() const { return m_settings.value(kGeometry).toByteArray(); }
QByteArray AppSettings::windowState() const { return m_settings.value(kState).toByteArray(); }
void AppSettings::setWindowLayout(const QByteArray& geometry, const QByteArray& state) {
  m_settings.setValue(kGeometry, geometry);
  m_settings.setValue(kState, state);
}

}  // namespace footnav::app
