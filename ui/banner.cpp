#include "ui/banner.hpp"

#include <QEvent>
#include <QHBoxLayout>
#include <QStyle>

namespace footnav::ui {

Banner::Banner(QWidget* parent) : QFrame(parent) {
  setObjectName(QStringLiteral("banner"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(10, 4, 6, 4);
  m_icon = new QLabel;
  m_text = new QLabel;
  m_text->setWordWrap(true);
  m_text->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_reconnect = new QPushButton;
  m_close = new QPushButton;
  m_close->setFlat(true);
  layout->addWidget(m_icon);
  layout->addWidget(m_text, 1);
  layout->addWidget(m_reconnect);
  layout->addWidget(m_close);
  connect(m_reconnect, &QPushButton::clicked, this, &Banner::reconnectRequested);
  connect(m_close, &QPushButton::clicked, this, &Banner::dismiss);
  m_hideTimer.setSingleShot(true);
  connect(&m_hideTimer, &QTimer::timeout, this, &Banner::dismiss);
  retranslateUi();
}

void Banner::changeEvent(QEvent* event) {
  QFrame::changeEvent(event);
  if (event->type() == QEvent::LanguageChange) retranslateUi();
}

void Banner::retranslateUi() {
  m_reconnect->setText(tr("Reconnect"));
  m_close->setText(tr("Dismiss"));
}

void Banner::show(const app::Notice& n) {
  m_hideTimer.stop();
  QString text = n.text;
  if (text == m_last && m_active) {
    ++m_repeats;
    text += tr("  (×%1)").arg(m_repeats + 1);
  } else {
    m_repeats = 0;
    m_last = n.text;
  }
  m_kind = n.kind;
  QString bg, fg, border;
  // The style's own icons: a glyph such as U+26D4 is in no font Debian
  // installs by default and showed as an empty box.
  QStyle::StandardPixmap icon = QStyle::SP_MessageBoxInformation;
  switch (n.level) {
    case app::Notice::Level::Error:
      bg = QStringLiteral("#FDECEA");
      fg = QStringLiteral("#8A1C14");
      border = QStringLiteral("#E8A39C");
      icon = QStyle::SP_MessageBoxCritical;
      break;
    case app::Notice::Level::Warning:
      bg = QStringLiteral("#FFF4D6");
      fg = QStringLiteral("#6E5200");
      border = QStringLiteral("#E6C65C");
      icon = QStyle::SP_MessageBoxWarning;
      break;
    default:
      bg = QStringLiteral("#E7F4EA");
      fg = QStringLiteral("#1E5B2E");
      border = QStringLiteral("#9CCBA8");
      icon = QStyle::SP_DialogApplyButton;
      break;
  }
  setStyleSheet(QStringLiteral("QFrame#banner{background:%1;border-bottom:1px solid %3;}"
                               "QFrame#banner QLabel{color:%2;}")
                    .arg(bg, fg, border));
  const int side = fontMetrics().height();
  m_icon->setPixmap(style()->standardIcon(icon, nullptr, this).pixmap(side, side));
  if (n.kind == app::Notice::Kind::Disconnected) {
    text += tr(" Everything received so far is kept.");
  }
  m_text->setText(text);
  m_reconnect->setVisible(n.kind == app::Notice::Kind::Disconnected);
  if (!m_active) {
    m_active = true;
    emit activeChanged(true);
  }
}

void Banner::dismiss() {
  m_hideTimer.stop();
  if (!m_active) return;
  m_active = false;
  emit activeChanged(false);
}

void Banner::hideLater(int ms) { m_hideTimer.start(ms); }

}  // namespace footnav::ui
