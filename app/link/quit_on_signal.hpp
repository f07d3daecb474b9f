// SIGINT / SIGTERM quit a Qt event loop cleanly (self-pipe + QSocketNotifier):
// the handler only writes a byte; the loop then closes files as usual. For
// footnav-cli `record` and `live` (cli.md: "end ... on SIGINT, closing their
// files cleanly").
#pragma once

#include <QObject>
#include <QSocketNotifier>

namespace footnav::link {

class QuitOnSignal : public QObject {
  Q_OBJECT
 public:
  /// Installs the handlers for SIGINT and SIGTERM (one instance per process).
  explicit QuitOnSignal(QObject* parent = nullptr);
  ~QuitOnSignal() override;
  [[nodiscard]] int signalNumber() const { return m_signal; }

 signals:
  void signalled(int signalNumber);

 private:
  QSocketNotifier* m_notifier = nullptr;
  int m_signal = 0;
};

}  // namespace footnav::link
