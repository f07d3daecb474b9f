// The connection toolbar: source (the demo's virtual module or a serial
// port, refreshed on hot-plug, its /dev/serial/by-id names, or any path typed
// in: a pty, a udev symlink), baud, encoding or protocol (FNB1, x-IMU3,
// OpenShoe), FNB1's host commands on connect and the link settings
// (LinkSettingsDialog: the start rate, the x-IMU3's), connect/disconnect, and the
// recording button with elapsed time and size. A language change re-sets
// every text it owns in place (retranslateUi), keeping what is selected,
// typed and connected.
#pragma once

#include "app/settings.hpp"
#include "app/sources.hpp"
#include "app/worker.hpp"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>

namespace footnav::ui {

class LinkSettingsDialog;

class ConnectionBar : public QToolBar {
  Q_OBJECT
 public:
  explicit ConnectionBar(app::PortEnumerator ports = link::systemPorts, QWidget* parent = nullptr);

  /// The spec the controls describe now.
  [[nodiscard]] app::SourceSpec spec() const;
  /// Selects a port by path or name (adds it when the enumerator does not list it, e.g. a pty).
  void selectPort(const QString& port);
  /// Keeps a typed path (a pty, /dev/footmodule) in the list across starts
  /// (QSettings "connection/typedPorts", newest first, at most kMaxRemembered).
  void rememberPort(const QString& port);
  [[nodiscard]] static QStringList rememberedPorts();
  static constexpr int kMaxRemembered = 8;
  /// The symlinks in `dir` (/dev/serial/by-id: stable names across re-plugs)
  /// as (link path, the device it points at), sorted by name.
  [[nodiscard]] static QList<QPair<QString, QString>> serialLinks(const QString& dir);
  /// Where serialLinks() looks (tests point it at a folder of their own).
  void setByIdDir(const QString& dir) {
    m_byIdDir = dir;
    refreshPorts();
  }
  void selectDemo();
  /// Shows `baud` in the baud box (the last one used, restored at start).
  void setBaud(qint32 baud);
  void setStatus(const app::WorkerStatus& status);
  void refreshPorts();
  /// The link settings spec() puts in (AppSettings' at construction, then what the dialog kept).
  [[nodiscard]] const app::LinkSettings& linkSettings() const { return m_linkSettings; }
  /// Opens the "Link settings" dialog (window-modal, not waiting for it): OK
  /// keeps its values here and in AppSettings, Cancel changes nothing.
  LinkSettingsDialog* openLinkSettings();
  [[nodiscard]] QComboBox* sourceBox() const { return m_source; }
  [[nodiscard]] QToolButton* connectButton() const { return m_connect; }
  [[nodiscard]] QToolButton* recordButton() const { return m_record; }
  [[nodiscard]] QLabel* recordingLabel() const { return m_recording; }
  [[nodiscard]] QLabel* deviceLabel() const { return m_device; }

 signals:
  void connectRequested(const footnav::app::SourceSpec& spec);
  void disconnectRequested();
  void recordRequested(bool on);

 protected:
  /// QEvent::LanguageChange (installTranslations): retranslateUi().
  void changeEvent(QEvent* event) override;

 private:
  /// Every text, tooltip and item text the bar owns, in the installed
  /// language; the connect button, recording time and device line are derived
  /// from the last status again. The constructor calls it too.
  void retranslateUi();
  /// The texts of the source items this bar names (the demo, the by-id
  /// links), a path being typed kept as typed.
  void retranslateSources();
  void showRecording();
  /// The start command's text, with the rate the link settings chose.
  void showStartRate();
  void showDevice();
  [[nodiscard]] static QString demoText();
  [[nodiscard]] static QString linkText(const QString& link, const QString& target);

  app::PortEnumerator m_ports;
  QString m_byIdDir = QStringLiteral("/dev/serial/by-id");
  QLabel* m_sourceLabel;
  QComboBox* m_source;
  QLabel* m_baudLabel;
  QComboBox* m_baud;
  QLabel* m_encodingLabel;
  QComboBox* m_encoding;  ///< FNB1's encodings and the protocols
  QToolButton* m_commands;
  QAction* m_requestInfo;
  QAction* m_sendStart;
  QAction* m_linkSettingsAction;
  app::LinkSettings m_linkSettings;
  QToolButton* m_connect;
  QToolButton* m_record;
  QLabel* m_recording;
  QLabel* m_device;
  QString m_deviceShown;
  app::WorkerStatus
      m_status;  ///< the last setStatus (its texts are made again on a language change)
  QTimer m_hotplug;
  bool m_live = false;
  int m_shownLive = -1;  ///< what the connect button shows (-1: not set yet)
};

}  // namespace footnav::ui
