#include "ui/connection_bar.hpp"

#include "ui/link_settings_dialog.hpp"

#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QHash>
#include <QIcon>
#include <QLineEdit>
#include <QMenu>
#include <QSettings>
#include <QSignalBlocker>

#include <algorithm>
#include <cstdint>

namespace footnav::ui {

void ConnectionBar::setBaud(qint32 baud) {
  if (baud > 0) m_baud->setCurrentText(QString::number(baud));
}

namespace {
constexpr int kHotplugMs = 1500;
const QString kDemo = QStringLiteral("demo:");
const QString kTypedKey = QStringLiteral("connection/typedPorts");

QSettings store() { return QSettings(QStringLiteral("footnav"), QStringLiteral("footnav")); }

QString humanBytes(qint64 b) {
  if (b < 1024) return QObject::tr("%1 B").arg(b);
  if (b < 1024 * 1024) return QObject::tr("%1 kB").arg(b / 1024.0, 0, 'f', 1);
  return QObject::tr("%1 MB").arg(b / (1024.0 * 1024.0), 0, 'f', 1);
}
}  // namespace

ConnectionBar::ConnectionBar(app::PortEnumerator ports, QWidget* parent)
    : QToolBar(parent),
      m_ports(std::move(ports)),
      m_linkSettings(app::AppSettings().linkSettings()) {
  setObjectName(QStringLiteral("connectionBar"));
  setMovable(false);
  m_sourceLabel = new QLabel;
  addWidget(m_sourceLabel);
  m_source = new QComboBox;
  m_source->setMinimumContentsLength(22);
  m_source->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  // Editable: a pseudo-terminal or a udev symlink (/dev/footmodule) is typed in.
  m_source->setEditable(true);
  m_source->setInsertPolicy(QComboBox::NoInsert);
  addWidget(m_source);
  m_baudLabel = new QLabel;
  addWidget(m_baudLabel);
  m_baud = new QComboBox;
  m_baud->setEditable(true);
  for (qint32 b : app::standardBauds()) m_baud->addItem(QString::number(b), b);
  m_baud->setCurrentText(QStringLiteral("921600"));
  addWidget(m_baud);
  m_encodingLabel = new QLabel;
  addWidget(m_encodingLabel);
  m_encoding = new QComboBox;
  m_encoding->setObjectName(QStringLiteral("encoding"));
  // Their texts: retranslateUi, by this order. The encodings of FNB1, then
  // the protocols footnav-cli's --protocol names (link::LinkOptions).
  for (const char* code : {"auto", "binary", "text", "x-imu3", "openshoe", "openshoe-lossless"}) {
    m_encoding->addItem(QString(), QString::fromLatin1(code));
  }
  addWidget(m_encoding);
  // FNB1's host commands on connect (footnav-cli --request-info, --start-rate),
  // and the link settings (the start rate, the x-IMU3's: --ximu3-*).
  m_commands = new QToolButton;
  m_commands->setObjectName(QStringLiteral("hostCommands"));
  m_commands->setPopupMode(QToolButton::InstantPopup);
  auto* menu = new QMenu(m_commands);
  m_requestInfo = menu->addAction(QString());
  m_requestInfo->setCheckable(true);
  m_requestInfo->setObjectName(QStringLiteral("requestInfo"));
  m_sendStart = menu->addAction(QString());
  m_sendStart->setCheckable(true);
  m_sendStart->setObjectName(QStringLiteral("sendStart"));
  menu->addSeparator();
  m_linkSettingsAction = menu->addAction(QString());
  m_linkSettingsAction->setObjectName(QStringLiteral("linkSettings"));
  connect(m_linkSettingsAction, &QAction::triggered, this, [this] { openLinkSettings(); });
  m_commands->setMenu(menu);
  addWidget(m_commands);
  connect(m_encoding, &QComboBox::currentIndexChanged, this, [this](int i) {
    const bool fnb1 = i >= 0 && i <= 2;  // FNB1's encodings
    m_requestInfo->setEnabled(fnb1);
    m_sendStart->setEnabled(fnb1);
  });
  addSeparator();
  m_connect = new QToolButton;
  m_connect->setIcon(QIcon(QStringLiteral(":/footnav/icons/connect.svg")));
  m_connect->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  addWidget(m_connect);
  connect(m_connect, &QToolButton::clicked, this, [this] {
    if (m_live) {
      emit disconnectRequested();
      return;
    }
    const app::SourceSpec s = spec();
    if (s.kind == app::SourceSpec::Kind::Serial &&
        m_source->findText(m_source->currentText()) < 0) {
      rememberPort(s.port);  // typed in: offered again next time
      selectPort(s.port);
    }
    emit connectRequested(s);
  });
  addSeparator();
  m_record = new QToolButton;
  m_record->setIcon(QIcon(QStringLiteral(":/footnav/icons/record.svg")));
  m_record->setCheckable(true);
  m_record->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  m_record->setEnabled(false);
  addWidget(m_record);
  connect(m_record, &QToolButton::clicked, this, [this](bool on) { emit recordRequested(on); });
  m_recording = new QLabel;
  m_recording->setMinimumWidth(150);
  addWidget(m_recording);
  m_device = new QLabel;  // who the device said it is (x-IMU3), and clipping
  m_device->setObjectName(QStringLiteral("deviceLabel"));
  addWidget(m_device);
  refreshPorts();
  retranslateUi();
  m_hotplug.setInterval(kHotplugMs);
  connect(&m_hotplug, &QTimer::timeout, this, &ConnectionBar::refreshPorts);
  m_hotplug.start();
}

void ConnectionBar::changeEvent(QEvent* event) {
  QToolBar::changeEvent(event);
  if (event->type() == QEvent::LanguageChange) retranslateUi();
}

void ConnectionBar::retranslateUi() {
  setWindowTitle(tr("Connection"));  // also the View menu's toggle for the bar
  m_sourceLabel->setText(tr(" Source "));
  m_source->lineEdit()->setPlaceholderText(tr("a port or a path, e.g. /dev/footmodule"));
  m_source->setToolTip(
      tr("The built-in virtual foot module, a serial port (the list follows hot-plug, with "
         "the /dev/serial/by-id names), or any path typed in: a pseudo-terminal or a udev "
         "symlink"));
  retranslateSources();
  m_baudLabel->setText(tr("  Baud "));
  m_encodingLabel->setText(tr("  Encoding "));
  // The same order as the constructor's items (their data is what spec() reads).
  m_encoding->setItemText(0, tr("Auto"));
  m_encoding->setItemText(1, tr("Binary FNB1"));
  m_encoding->setItemText(2, tr("Text lines"));
  // A real x-IMU3 is found by Auto too; this forces it (and makes the demo one).
  m_encoding->setItemText(3, tr("x-IMU3"));
  m_encoding->setItemText(4, tr("OpenShoe"));
  m_encoding->setItemText(5, tr("OpenShoe, lossless"));
  m_encoding->setToolTip(
      tr("How the module speaks: FNB1 binary or text lines (Auto tells them, and an x-IMU3, "
         "by the stream), the x-IMU3 forced, or OpenShoe / oblu (told to start on connect; "
         "lossless: every package is acknowledged)"));
  m_commands->setText(tr("Commands"));
  m_commands->setToolTip(
      tr("Commands the window sends an FNB1 module on every connect, and the link settings"));
  m_requestInfo->setText(tr("Ask for the device info"));
  showStartRate();
  m_linkSettingsAction->setText(tr("Link settings…"));
  m_connect->setText(m_live ? tr("Disconnect") : tr("Connect"));
  m_record->setText(tr("Record"));
  m_record->setToolTip(tr("Record the live link: samples as a footnav CSV log and the raw bytes"));
  showRecording();
  m_deviceShown.clear();  // made again even when the device said nothing new
  showDevice();
}

void ConnectionBar::showStartRate() {
  m_sendStart->setText(
      m_linkSettings.startRateHz == 0
          ? tr("Start streaming at the module's rate (stop on disconnect)")
          : tr("Start streaming at %1 Hz (stop on disconnect)").arg(m_linkSettings.startRateHz));
}

LinkSettingsDialog* ConnectionBar::openLinkSettings() {
  auto* dlg = new LinkSettingsDialog(m_linkSettings, this);
  dlg->setAttribute(Qt::WA_DeleteOnClose);
  connect(dlg, &QDialog::accepted, this, [this, dlg] {
    m_linkSettings = dlg->settings();
    app::AppSettings().setLinkSettings(m_linkSettings);
    showStartRate();
  });
  dlg->open();
  return dlg;
}

QString ConnectionBar::demoText() { return tr("Demo: virtual module (office)"); }

QString ConnectionBar::linkText(const QString& link, const QString& target) {
  return tr("%1 (→ %2)").arg(link, QFileInfo(target).fileName());
}

void ConnectionBar::retranslateSources() {
  // Setting the current item's text sets the line edit's: a path being typed
  // (a text that is not the current item's) is put back afterwards.
  const int shown = m_source->currentIndex();
  const QString text = m_source->currentText();
  const bool typing = shown >= 0 ? text != m_source->itemText(shown) : !text.isEmpty();
  QHash<QString, QString> links;  // by-id link -> its device
  for (const auto& l : serialLinks(m_byIdDir)) links.insert(l.first, l.second);
  const QSignalBlocker block(m_source);
  for (int i = 0; i < m_source->count(); ++i) {
    const QString data = m_source->itemData(i).toString();
    if (data == kDemo) {
      m_source->setItemText(i, demoText());
    } else if (const auto it = links.constFind(data); it != links.constEnd()) {
      m_source->setItemText(i, linkText(it.key(), it.value()));
    }
  }
  if (typing) m_source->setEditText(text);
}

QList<QPair<QString, QString>> ConnectionBar::serialLinks(const QString& dir) {
  QList<QPair<QString, QString>> out;
  const QFileInfoList links =
      QDir(dir).entryInfoList(QDir::System | QDir::Files | QDir::NoDotAndDotDot, QDir::Name);
  for (const QFileInfo& fi : links) {
    if (fi.isSymLink()) out.append({fi.absoluteFilePath(), fi.canonicalFilePath()});
  }
  return out;
}

QStringList ConnectionBar::rememberedPorts() { return store().value(kTypedKey).toStringList(); }

void ConnectionBar::rememberPort(const QString& port) {
  if (port.isEmpty() || port == kDemo) return;
  QStringList typed = rememberedPorts();
  typed.removeAll(port);
  typed.prepend(port);
  while (typed.size() > kMaxRemembered) typed.removeLast();
  store().setValue(kTypedKey, typed);
  refreshPorts();
}

void ConnectionBar::refreshPorts() {
  // Live the source cannot change, and enumerating the ports (udev) was a
  // twentieth of the live window's CPU: looked at again after a disconnect.
  if (m_live && sender() == &m_hotplug) return;
  // What the box shows now: an item, or a path being typed (kept as typed).
  const int shown = m_source->currentIndex();
  const QString text = m_source->currentText();
  const bool typing = shown >= 0 ? text != m_source->itemText(shown) : !text.isEmpty();
  const QString current = typing ? QString() : m_source->currentData().toString();
  QList<link::PortInfo> ports = m_ports ? m_ports() : QList<link::PortInfo>{};
  const QList<QPair<QString, QString>> byId = serialLinks(m_byIdDir);
  QList<QPair<QString, QString>> items{{demoText(), kDemo}};
  for (const auto& p : ports) items.append({p.displayName(), p.path});
  for (const auto& l : byId) items.append({linkText(l.first, l.second), l.first});
  QStringList wanted;
  for (const auto& it : items) wanted << it.second;
  // Typed paths (a pty) stay even when the enumerator does not list them.
  QStringList extra = rememberedPorts();
  if (!current.isEmpty()) extra.prepend(current);
  for (const QString& e : extra) {
    if (!wanted.contains(e)) {
      items.append({e, e});
      wanted << e;
    }
  }
  QStringList have;
  for (int i = 0; i < m_source->count(); ++i) have << m_source->itemData(i).toString();
  if (wanted == have) return;
  m_source->blockSignals(true);
  m_source->clear();
  for (const auto& it : items) m_source->addItem(it.first, it.second);
  const int idx = m_source->findData(current.isEmpty() && !typing ? kDemo : current);
  m_source->setCurrentIndex(idx >= 0 ? idx : 0);
  if (typing) m_source->setEditText(text);
  m_source->blockSignals(false);
}

void ConnectionBar::selectPort(const QString& port) {
  int idx = m_source->findData(port);
  if (idx < 0) {
    m_source->addItem(port, port);
    idx = m_source->count() - 1;
  }
  m_source->setCurrentIndex(idx);
}

void ConnectionBar::selectDemo() { m_source->setCurrentIndex(m_source->findData(kDemo)); }

app::SourceSpec ConnectionBar::spec() const {
  app::SourceSpec s;
  // A typed path, or the item whose text the box shows.
  const QString text = m_source->currentText().trimmed();
  const int shown = m_source->findText(text);
  const QString data = shown >= 0 ? m_source->itemData(shown).toString() : text;
  s.kind =
      data == kDemo || data.isEmpty() ? app::SourceSpec::Kind::Demo : app::SourceSpec::Kind::Serial;
  s.port = s.kind == app::SourceSpec::Kind::Demo ? kDemo : data;
  bool ok = false;
  const int baud = m_baud->currentText().toInt(&ok);
  s.baud = ok && baud > 0 ? baud : 921600;
  s.xImu3 = m_linkSettings.xImu3;  // an x-IMU3 forced, or found by Auto (and the demo's)
  const QString code = m_encoding->currentData().toString();
  if (code.startsWith(QLatin1String("openshoe"))) {
    // OpenShoe streams only when told to: raw IMU output at every tick on connect.
    s.protocol = link::LinkProtocol::OpenShoe;
    s.openShoeLossless = code.endsWith(QLatin1String("lossless"));
    s.startRateHz = 0;
    return s;
  }
  s.encoding = io::encodingFromString(code.toStdString());
  if (s.encoding == io::Encoding::XImu3) {
    s.protocol = link::LinkProtocol::XImu3;  // talked to by the session, no FNB1 command
    return s;
  }
  s.requestInfo = m_requestInfo->isChecked();
  if (m_sendStart->isChecked())
    s.startRateHz = m_linkSettings.startRateHz;  // 0: the module's default
  return s;
}

void ConnectionBar::setStatus(const app::WorkerStatus& st) {
  m_status = st;
  const bool wasLive = m_live;
  m_live = st.mode == app::WorkerStatus::Mode::Live;
  if (wasLive && !m_live) refreshPorts();
  // Only on a change: a status comes 30 times a second, and a new SVG icon
  // is rendered again each time.
  if (m_shownLive != int(m_live)) {
    m_shownLive = int(m_live);
    m_connect->setText(m_live ? tr("Disconnect") : tr("Connect"));
    m_connect->setIcon(QIcon(m_live ? QStringLiteral(":/footnav/icons/disconnect.svg")
                                    : QStringLiteral(":/footnav/icons/connect.svg")));
  }
  m_record->setEnabled(m_live);
  if (m_record->isChecked() != st.recording) m_record->setChecked(st.recording);
  showRecording();
  showDevice();
}

void ConnectionBar::showRecording() {
  const app::WorkerStatus& st = m_status;
  if (st.recording) {
    const qint64 s = st.recordingMs / 1000;
    m_recording->setText(tr("<span style='color:#C62828'>●</span> REC %1:%2  %3")
                             .arg(s / 60, 2, 10, QLatin1Char('0'))
                             .arg(s % 60, 2, 10, QLatin1Char('0'))
                             .arg(humanBytes(st.recordingBytes)));
    m_recording->setToolTip(st.recordingPath);
  } else {
    m_recording->clear();
  }
}

void ConnectionBar::showDevice() {
  const app::WorkerStatus& st = m_status;
  QString device = st.device.toHtmlEscaped();
  if (st.clippedSamples > 0) {
    device += tr("  <span style='color:#C62828'>%n sample(s) clipped</span>", "",
                 static_cast<int>(std::min<quint64>(st.clippedSamples, INT32_MAX)));
  }
  if (device != m_deviceShown) {  // only on a change (30 statuses a second)
    m_deviceShown = device;
    m_device->setText(device);
    m_device->setToolTip(
        st.clippedSamples > 0
            ? tr("The accelerometer reached its range (x-IMU3: 24 g, 16 g before 2020): a "
                 "clipped heel strike makes the track drift.")
            : QString());
  }
}

}  // namespace footnav::ui
