// The window's one place for trouble: a coloured strip with a sentence and at
// most one action (Reconnect), never a modal dialog. Repeats of the same
// sentence are counted, not stacked.
#pragma once

#include "app/worker.hpp"

#include <QFrame>
#include <QLabel>
#include <QPushButton>
#include <QTimer>

namespace footnav::ui {

class Banner : public QFrame {
  Q_OBJECT
 public:
  explicit Banner(QWidget* parent = nullptr);
  void show(const app::Notice& notice);
  /// Hides after `ms` unless something newer is shown.
  void hideLater(int ms);
  void dismiss();
  /// Shown (the window shows the bar that holds it while this is true).
  [[nodiscard]] bool isActive() const { return m_active; }
  [[nodiscard]] QString text() const { return m_text->text(); }
  [[nodiscard]] app::Notice::Kind kind() const { return m_kind; }
  [[nodiscard]] bool reconnectOffered() const { return !m_reconnect->isHidden(); }

 signals:
  void reconnectRequested();
  void activeChanged(bool active);

 protected:
  /// QEvent::LanguageChange: the buttons' texts again. A sentence already
  /// shown stays in the language it was said in (the notice brings it made).
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();
  QLabel* m_icon;
  QLabel* m_text;
  QPushButton* m_reconnect;
  QPushButton* m_close;
  QTimer m_hideTimer;
  QString m_last;
  int m_repeats = 0;
  bool m_active = false;
  app::Notice::Kind m_kind = app::Notice::Kind::General;
};

}  // namespace footnav::ui
