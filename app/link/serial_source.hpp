// The foot module on a serial port (USB CDC, UART bridge, Bluetooth SPP, or a
// pseudo-terminal), after QGroundControl's SerialLink (style.md): the port is
// created on the worker thread that owns this object; the connected flag is
// published only after full success; "disconnected" is emitted only if
// "connected" was; each error is reported once per connection. An unplugged
// cable is reported at once and the port is reopened when it comes back,
// found again by USB vendor/product/serial where it has them, else by path.
#pragma once

#include "app/link/byte_source.hpp"
#include "app/link/link_options.hpp"

#include <QList>
#include <QMetaType>
#include <QSerialPort>
#include <QTimer>

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>

namespace footnav::link {

/// One serial port as the enumerator sees it.
struct PortInfo {
  QString path;         ///< device node, "/dev/ttyACM0"
  QString name;         ///< "ttyACM0"
  QString description;  ///< "FM9 foot module"
  QString manufacturer;
  QString serialNumber;  ///< USB iSerial, empty if none
  std::optional<quint16> vendorId;
  std::optional<quint16> productId;

  /// "/dev/ttyACM0 (FM9 foot module, 1234:5678, SN 0042)".
  [[nodiscard]] QString displayName() const;
  [[nodiscard]] bool hasUsbIdentity() const {
    return vendorId.has_value() && productId.has_value();
  }
  /// Same physical module: vendor, product and (when both have one) serial match.
  [[nodiscard]] bool sameUsbDevice(const PortInfo& other) const;
  bool operator==(const PortInfo&) const = default;
};

/// Lists the ports; injectable so tests run without hardware (QGC's SerialPortManager).
using PortEnumerator = std::function<QList<PortInfo>()>;
/// QSerialPortInfo::availablePorts() as PortInfo.
[[nodiscard]] QList<PortInfo> systemPorts();

/// Which host commands to send on connect (serial-protocol.md, host to module).
struct SerialSettings {
  QString port;                              ///< "/dev/ttyACM0", "ttyACM0" or a symlink
  qint32 baud = 921600;                      ///< serial-protocol.md: 921600 binary, 115200 text
  bool reconnect = true;                     ///< reopen automatically after a hang-up
  int reconnectIntervalMs = 250;             ///< how often to look for the port again
  int hotplugIntervalMs = 1000;              ///< port list poll
  std::optional<std::uint16_t> startRateHz;  ///< send FNB1 0x20 (start at this rate) on connect
  bool requestInfo = false;                  ///< send FNB1 0x22 (device info) on connect
  /// Host commands in this protocol. OpenShoe: startRateHz set = 0x40 raw IMU output
  /// at every IMU tick on connect (the module's own rate), 0x22 to stop; no info request.
  /// XImu3: none here (the x-IMU3 has no start or stop; LinkSession's XImu3Host talks to it).
  LinkProtocol protocol = LinkProtocol::Fnb1;
  bool openShoeLossless = false;  ///< OpenShoe: lossless mode (the host ACKs each package)
};

/// The settings of `port` at `baud` that send the host commands of `link` on
/// connect (its protocol, start and info requests); reconnect as the default.
[[nodiscard]] SerialSettings serialSettings(const QString& port, qint32 baud,
                                            const LinkOptions& link);

/// Why open() failed.
enum class PortError { None, Missing, Busy, PermissionDenied, Other };

class SerialSource : public ByteSource {
  Q_OBJECT
 public:
  explicit SerialSource(SerialSettings settings, PortEnumerator enumerator = systemPorts,
                        QObject* parent = nullptr);
  ~SerialSource() override;

  bool open() override;
  void close() override;
  [[nodiscard]] bool isOpen() const override { return m_connected.load(); }
  [[nodiscard]] QString description() const override;
  void write(const QByteArray& bytes) override;

  [[nodiscard]] const SerialSettings& settings() const { return m_settings; }
  /// Takes effect at the next open().
  void setSettings(const SerialSettings& s) { m_settings = s; }
  /// The list as of the last poll (hot-plug watch runs from construction).
  [[nodiscard]] const QList<PortInfo>& ports() const { return m_ports; }
  /// Polls the enumerator now; emits portsChanged if the list differs.
  void refreshPorts();
  /// True between a hang-up and the reconnect (or close()).
  [[nodiscard]] bool isReconnecting() const { return m_reconnectTimer.isActive(); }
  [[nodiscard]] PortError lastError() const { return m_lastError; }
  /// How many times the port was connected (1 after open, +1 per reconnect).
  [[nodiscard]] int connectionCount() const { return m_connections; }

  /// Host commands of settings().protocol (ignored by modules that stream from power-up).
  void sendStart(std::uint16_t rateHz);
  void sendStop();
  void requestDeviceInfo();
  /// Waits up to `timeoutMs` for queued writes to leave (before a close).
  bool flushWrites(int timeoutMs);

  /// The sentence for an open failure (also used by tests and the CLI).
  [[nodiscard]] static QString openErrorSentence(PortError e, const QString& path,
                                                 const QString& detail = {});

 signals:
  /// The port list changed (hot-plug).
  void portsChanged(const QList<footnav::link::PortInfo>& ports);

 private:
  [[nodiscard]] QString resolvedPath() const;
  [[nodiscard]] std::optional<PortInfo> findPort(const QString& path) const;
  [[nodiscard]] QString reconnectPath() const;
  /// Opens the port; on failure sets m_lastError and returns the sentence.
  bool tryOpen(const QString& path, QString* sentence);
  void onReadyRead();
  void onPortError(QSerialPort::SerialPortError error);
  void onHangup(const QString& why);
  void onReconnectTick();
  void reportError(const QString& sentence);
  void sendConnectCommands();
  void dropPort();

  SerialSettings m_settings;
  PortEnumerator m_enumerator;
  QList<PortInfo> m_ports;
  QSerialPort* m_port = nullptr;
  QTimer m_hotplugTimer;
  QTimer m_reconnectTimer;
  std::atomic<bool> m_connected{false};
  bool m_errorReported = false;  ///< one error per connection
  PortError m_lastError = PortError::None;
  std::optional<PortInfo> m_identity;  ///< what was connected, to find it again
  QString m_openPath;
  int m_connections = 0;
};

}  // namespace footnav::link

Q_DECLARE_METATYPE(footnav::link::PortInfo)
