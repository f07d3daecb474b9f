#include "app/link/serial_source.hpp"

#include "app/link/host_commands.hpp"
#include "nav/io/openshoe.hpp"

#include <QFileInfo>
#include <QSerialPortInfo>

#include <unistd.h>
#include <cerrno>

namespace footnav::link {

QString PortInfo::displayName() const {
  QStringList parts;
  if (!description.isEmpty())
    parts << description;
  else if (!manufacturer.isEmpty())
    parts << manufacturer;
  if (hasUsbIdentity()) {
    parts << QStringLiteral("%1:%2")
                 .arg(*vendorId, 4, 16, QLatin1Char('0'))
                 .arg(*productId, 4, 16, QLatin1Char('0'));
  }
  if (!serialNumber.isEmpty()) parts << QStringLiteral("SN %1").arg(serialNumber);
  return parts.isEmpty() ? path
                         : QStringLiteral("%1 (%2)").arg(path, parts.join(QStringLiteral(", ")));
}

bool PortInfo::sameUsbDevice(const PortInfo& other) const {
  if (!hasUsbIdentity() || !other.hasUsbIdentity()) return false;
  if (vendorId != other.vendorId || productId != other.productId) return false;
  if (!serialNumber.isEmpty() && !other.serialNumber.isEmpty())
    return serialNumber == other.serialNumber;
  return true;
}

QList<PortInfo> systemPorts() {
  QList<PortInfo> out;
  for (const QSerialPortInfo& qi : QSerialPortInfo::availablePorts()) {
    PortInfo p;
    p.path = qi.systemLocation();
    p.name = qi.portName();
    p.description = qi.description();
    p.manufacturer = qi.manufacturer();
    p.serialNumber = qi.serialNumber();
    if (qi.hasVendorIdentifier()) p.vendorId = qi.vendorIdentifier();
    if (qi.hasProductIdentifier()) p.productId = qi.productIdentifier();
    out.push_back(p);
  }
  return out;
}

SerialSettings serialSettings(const QString& port, qint32 baud, const LinkOptions& link) {
  SerialSettings s;
  s.port = port;
  s.baud = baud;
  s.startRateHz = link.startRateHz;
  s.requestInfo = link.requestInfo;
  s.protocol = link.protocol;
  s.openShoeLossless = link.openShoeLossless;
  return s;
}

SerialSource::SerialSource(SerialSettings settings, PortEnumerator enumerator, QObject* parent)
    : ByteSource(parent),
      m_settings(std::move(settings)),
      m_enumerator(enumerator ? std::move(enumerator) : PortEnumerator(systemPorts)),
      m_hotplugTimer(this),
      m_reconnectTimer(this) {
  qRegisterMetaType<footnav::link::PortInfo>();
  qRegisterMetaType<QList<footnav::link::PortInfo>>();
  m_ports = m_enumerator();
  connect(&m_hotplugTimer, &QTimer::timeout, this, &SerialSource::refreshPorts);
  connect(&m_reconnectTimer, &QTimer::timeout, this, &SerialSource::onReconnectTick);
  m_hotplugTimer.start(std::max(50, m_settings.hotplugIntervalMs));
}

SerialSource::~SerialSource() {
  m_reconnectTimer.stop();
  dropPort();
}

QString SerialSource::resolvedPath() const {
  const QString p = m_settings.port;
  if (p.isEmpty() || p.contains(QLatin1Char('/'))) return p;
  return QStringLiteral("/dev/") + p;  // "ttyACM0" as QSerialPortInfo names it
}

std::optional<PortInfo> SerialSource::findPort(const QString& path) const {
  const QString canonical = QFileInfo(path).canonicalFilePath();
  for (const PortInfo& p : m_ports) {
    if (p.path == path ||
        (!canonical.isEmpty() && QFileInfo(p.path).canonicalFilePath() == canonical)) {
      return p;
    }
  }
  return std::nullopt;
}

QString SerialSource::description() const {
  const QString path = m_openPath.isEmpty() ? resolvedPath() : m_openPath;
  if (m_identity) return m_identity->displayName();
  return path;
}

QString SerialSource::openErrorSentence(PortError e, const QString& path, const QString& detail) {
  switch (e) {
    case PortError::Missing:
      return tr("The port %1 does not exist: is the module plugged in and switched on?").arg(path);
    case PortError::Busy:
      return tr("The port %1 is busy: another program has it open (close it, or "
                "another footnav window).")
          .arg(path);
    case PortError::PermissionDenied:
      return tr("Permission denied on %1. On Linux, add yourself to the 'dialout' "
                "group (sudo usermod -aG dialout $USER), then log out and in again.")
          .arg(path);
    case PortError::Other:
      return tr("Cannot open the port %1: %2.").arg(path, detail);
    case PortError::None:
      break;
  }
  return {};
}

bool SerialSource::tryOpen(const QString& path, QString* sentence) {
  dropPort();
  if (path.isEmpty() || !QFileInfo::exists(path)) {
    m_lastError = PortError::Missing;
    *sentence = openErrorSentence(m_lastError, path.isEmpty() ? tr("(none)") : path);
    return false;
  }
  m_port = new QSerialPort(this);
  m_port->setPortName(path);
  m_port->setBaudRate(m_settings.baud);
  m_port->setDataBits(QSerialPort::Data8);
  m_port->setParity(QSerialPort::NoParity);
  m_port->setStopBits(QSerialPort::OneStop);
  m_port->setFlowControl(QSerialPort::NoFlowControl);
  if (!m_port->open(QIODevice::ReadWrite)) {
    const QSerialPort::SerialPortError err = m_port->error();
    const QString detail = m_port->errorString();
    if (err == QSerialPort::DeviceNotFoundError) {
      m_lastError = PortError::Missing;
    } else if (err == QSerialPort::PermissionError || err == QSerialPort::OpenError) {
      // Qt reports EACCES and EBUSY (TIOCEXCL, lock file) alike; access() tells them apart.
      const QByteArray native = path.toLocal8Bit();
      const bool denied = ::access(native.constData(), R_OK | W_OK) != 0 && errno == EACCES;
      m_lastError = denied ? PortError::PermissionDenied : PortError::Busy;
    } else {
      m_lastError = PortError::Other;
    }
    *sentence = openErrorSentence(m_lastError, path, detail);
    dropPort();
    return false;
  }
  connect(m_port, &QSerialPort::readyRead, this, &SerialSource::onReadyRead);
  connect(m_port, &QSerialPort::errorOccurred, this, &SerialSource::onPortError);
  m_lastError = PortError::None;
  m_openPath = path;
  return true;
}

bool SerialSource::open() {
  close();
  refreshPorts();
  const QString path = resolvedPath();
  m_errorReported = false;  // a new connection attempt may say what is wrong again
  QString sentence;
  if (!tryOpen(path, &sentence)) {
    reportError(sentence);
    return false;
  }
  m_identity = findPort(path);
  ++m_connections;
  m_errorReported = false;
  m_connected.store(true);  // published only now: the port is open and configured
  emit connectionChanged(true,
                         tr("Connected to %1 at %2 baud.").arg(description()).arg(m_settings.baud));
  sendConnectCommands();
  return true;
}

void SerialSource::close() {
  m_reconnectTimer.stop();
  const bool was = m_connected.exchange(false);
  dropPort();
  if (was) emit connectionChanged(false, tr("Closed %1.").arg(description()));
}

void SerialSource::dropPort() {
  if (m_port == nullptr) return;
  m_port->disconnect(this);
  if (m_port->isOpen()) m_port->close();
  m_port->deleteLater();
  m_port = nullptr;
}

void SerialSource::write(const QByteArray& bytes) {
  if (m_port != nullptr && m_connected.load()) m_port->write(bytes);
}

namespace {
QByteArray bytes(const std::vector<std::uint8_t>& v) {
  return QByteArray(reinterpret_cast<const char*>(v.data()), static_cast<qsizetype>(v.size()));
}
}  // namespace

void SerialSource::sendStart(std::uint16_t rateHz) {
  if (m_settings.protocol == LinkProtocol::XImu3) return;  // streams once enabled (no start)
  if (m_settings.protocol == LinkProtocol::OpenShoe) {
    write(bytes(io::openshoe::startRawImuCommand(1, m_settings.openShoeLossless)));
  } else {
    write(fnb1StartCommand(rateHz));
  }
}

void SerialSource::sendStop() {
  if (m_settings.protocol == LinkProtocol::XImu3) return;
  write(m_settings.protocol == LinkProtocol::OpenShoe ? bytes(io::openshoe::stopOutputCommand())
                                                      : fnb1StopCommand());
}

void SerialSource::requestDeviceInfo() {
  if (m_settings.protocol == LinkProtocol::Fnb1) write(fnb1InfoCommand());  // OpenShoe has none
}

bool SerialSource::flushWrites(int timeoutMs) {
  if (m_port == nullptr || m_port->bytesToWrite() == 0) return true;
  return m_port->waitForBytesWritten(timeoutMs);
}

void SerialSource::sendConnectCommands() {
  if (m_settings.requestInfo) requestDeviceInfo();
  if (m_settings.startRateHz) sendStart(*m_settings.startRateHz);
}

void SerialSource::onReadyRead() {
  if (m_port == nullptr) return;
  const QByteArray data = m_port->readAll();
  if (!data.isEmpty()) emit bytesArrived(data, monotonicUs());
}

void SerialSource::onPortError(QSerialPort::SerialPortError error) {
  if (error == QSerialPort::NoError || error == QSerialPort::TimeoutError) return;
  const QString detail = m_port != nullptr ? m_port->errorString() : QString();
  if (error == QSerialPort::ResourceError || error == QSerialPort::ReadError) {
    // An unplugged USB cable is a ResourceError; a pseudo-terminal whose writer
    // closed reads end-of-file, which Qt reports as a ReadError. Both: hang-up.
    onHangup(detail);
    return;
  }
  reportError(tr("Error on %1: %2.").arg(description(), detail));
}

void SerialSource::onHangup(const QString& why) {
  const bool was = m_connected.exchange(false);
  // Keep reading what the kernel still holds before letting go of the port.
  if (m_port != nullptr && m_port->bytesAvailable() > 0) onReadyRead();
  dropPort();
  if (was) {
    // Whole sentences, so a translation can order them as its language needs.
    const QString d = description();
    QString msg;
    if (why.isEmpty()) {
      msg = m_settings.reconnect
                ? tr("Lost the connection to %1: the cable was unplugged or the module hung up. "
                     "Waiting for it to come back.")
                      .arg(d)
                : tr("Lost the connection to %1: the cable was unplugged or the module hung up.")
                      .arg(d);
    } else {
      msg = m_settings.reconnect
                ? tr("Lost the connection to %1: the cable was unplugged or the module hung up "
                     "(%2). Waiting for it to come back.")
                      .arg(d, why)
                : tr("Lost the connection to %1: the cable was unplugged or the module hung up "
                     "(%2).")
                      .arg(d, why);
    }
    emit connectionChanged(false, msg);
  }
  if (m_settings.reconnect) m_reconnectTimer.start(std::max(20, m_settings.reconnectIntervalMs));
}

QString SerialSource::reconnectPath() const {
  if (m_identity && m_identity->hasUsbIdentity()) {
    for (const PortInfo& p : m_ports) {
      if (p.sameUsbDevice(*m_identity)) return p.path;  // may have moved, ttyACM0 -> ttyACM1
    }
    return {};
  }
  return resolvedPath();
}

void SerialSource::onReconnectTick() {
  if (m_identity && m_identity->hasUsbIdentity()) refreshPorts();
  const QString path = reconnectPath();
  if (path.isEmpty() || !QFileInfo::exists(path)) return;
  QString sentence;
  if (!tryOpen(path, &sentence)) {
    if (m_lastError == PortError::PermissionDenied || m_lastError == PortError::Busy) {
      reportError(sentence);  // worth saying; a still-missing port is not
    }
    return;
  }
  m_reconnectTimer.stop();
  if (auto found = findPort(path)) m_identity = found;
  ++m_connections;
  m_errorReported = false;
  m_connected.store(true);
  emit connectionChanged(true, tr("Reconnected to %1.").arg(description()));
  sendConnectCommands();
}

void SerialSource::reportError(const QString& sentence) {
  if (m_errorReported || sentence.isEmpty()) return;
  m_errorReported = true;
  emit errorOccurred(sentence);
}

void SerialSource::refreshPorts() {
  QList<PortInfo> now = m_enumerator();
  if (now == m_ports) return;
  m_ports = std::move(now);
  emit portsChanged(m_ports);
}

}  // namespace footnav::link
