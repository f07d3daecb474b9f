#include "ui/connection_bar.hpp"

#include <QIcon>

namespace footnav::ui {

void ConnectionBar::setBaud(qint32 baud) {
  if (baud > 0) m_baud->setCurrentText(QString::number(baud));
}

namespace {
constexpr int kHotplugMs = 1500;
const QString kDemo = QStringLiteral("demo:");

QString humanBytes(qint64 b) {
  if (b < 1024) return QObject::tr("%1 B").arg(b);
  if (b < 1024 * 1024) return QObject::tr("%1 kB").arg(b / 1024.0, 0, 'f', 1);
  return QObject::tr("%1 MB").arg(b / (1024.0 * 1024.0), 0, 'f', 1);
}
}  // namespace

ConnectionBar::ConnectionBar(app::PortEnumerator ports, QWidget* parent)
    : QToolBar(tr("Connection"), parent), m_ports(std::move(ports)) {
  setObjectName(QStringLiteral("connectionBar"));
  setMovable(false);
  addWidget(new QLabel(tr(" Source ")));
  m_source = new QComboBox;
  m_source->setMinimumContentsLength(26);
  m_source->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  m_source->setToolTip(
      tr("The built-in virtual foot module, or a serial port (list follows hot-plug)"));
  addWidget(m_source);
  addWidget(new QLabel(tr("  Baud ")));
  m_baud = new QComboBox;
  m_baud->setEditable(true);
  for (qint32 b : app::standardBauds()) m_baud->addItem(QString::number(b), b);
  m_baud->setCurrentText(QStringLiteral("921600"));
  addWidget(m_baud);
  addWidget(new QLabel(tr("  Encoding ")));
  m_encoding = new QComboBox;
  m_encoding->addItem(tr("Auto"), QStringLiteral("auto"));
  m_encoding->addItem(tr("Binary FNB1"), QStringLiteral("binary"));
  m_encoding->addItem(tr("Text lines"), QStringLiteral("text"));
  addWidget(m_encoding);
  addSeparator();
  m_connect = new QToolButton;
  m_connect->setIcon(QIcon(QStringLiteral(":/footnav/icons/connect.svg")));
  m_connect->setText(tr("Connect"));
  m_connect->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  addWidget(m_connect);
  connect(m_connect, &QToolButton::clicked, this, [this] {
    if (m_live) {
      emit disconnectRequested();
    } else {
      emit connectRequested(spec());
    }
  });
  addSeparator();
  m_record = new QToolButton;
  m_record->setIcon(QIcon(QStringLiteral(":/footnav/icons/record.svg")));
  m_record->setText(tr("Record"));
  m_record->setCheckable(true);
  m_record->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  m_record->setToolTip(tr("Record the live link: samples as a footnav CSV log and the raw bytes"));
  m_record->setEnabled(false);
  addWidget(m_record);
  connect(m_record, &QToolButton::clicked, this, [this](bool on) { emit recordRequested(on); });
  m_recording = new QLabel;
  m_recording->setMinimumWidth(150);
  addWidget(m_recording);
  refreshPorts();
  m_hotplug.setInterval(kHotplugMs);
  connect(&m_hotplug, &QTimer::timeout, this, &ConnectionBar::refreshPorts);
  m_hotplug.start();
}

void ConnectionBar::refreshPorts() {
  const QString current = m_source->currentData().toString();
  QList<link::PortInfo> ports = m_ports ? m_ports() : QList<link::PortInfo>{};
  QStringList wanted{kDemo};
  for (const auto& p : ports) wanted << p.path;
  QStringList have;
  for (int i = 0; i < m_source->count(); ++i) have << m_source->itemData(i).toString();
  // A port the user typed (a pty) stays even when the enumerator does not list it.
  if (!current.isEmpty() && !wanted.contains(current)) wanted << current;
  if (wanted == have) return;
  m_source->blockSignals(true);
  m_source->clear();
  m_source->addItem(tr("Demo: virtual foot module (paper route)"), kDemo);
  for (const auto& p : ports) m_source->addItem(p.displayName(), p.path);
  if (!current.isEmpty() && current != kDemo && m_source->findData(current) < 0) {
    m_source->addItem(current, current);
  }
  const int idx = m_source->findData(current);
  m_source->setCurrentIndex(idx >= 0 ? idx : 0);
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
  const QString data = m_source->currentData().toString();
  s.kind = data == kDemo ? app::SourceSpec::Kind::Demo : app::SourceSpec::Kind::Serial;
  s.port = data;
  bool ok = false;
  const int baud = m_baud->currentText().toInt(&ok);
  s.baud = ok && baud > 0 ? baud : 921600;
  s.encoding = io::encodingFromString(m_encoding->currentData().toString().toStdString());
  return s;
}

void ConnectionBar::setStatus(const app::WorkerStatus& st) {
  m_live = st.mode == app::WorkerStatus::Mode::Live;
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

}  // namespace footnav::ui
