// The connection bar's "Link settings" (Commands menu, issue 13): what
// footnav-cli record / live take as --start-rate and --ximu3-rate,
// --ximu3-mag-rate, --ximu3-form, --ximu3-keep-settings and --accel-range,
// with the values the CLI takes (XImu3Settings::validate's rates and
// ranges, the start command's 16-bit rate). OK keeps them (the bar saves
// them in AppSettings); they go into the SourceSpec at the next connect.
// Made on demand, so its texts are translated at construction.
#pragma once

#include "app/settings.hpp"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QSpinBox;

namespace footnav::ui {

class LinkSettingsDialog : public QDialog {
  Q_OBJECT
 public:
  explicit LinkSettingsDialog(const app::LinkSettings& settings, QWidget* parent = nullptr);

  /// The settings as the fields show them now.
  [[nodiscard]] app::LinkSettings settings() const;

 private:
  /// The x-IMU3 fields are off while "keep the device's settings" is ticked.
  void updateEnabled();

  QSpinBox* m_startRate;
  QComboBox* m_xRate;
  QComboBox* m_xMagRate;
  QComboBox* m_xForm;
  QCheckBox* m_xKeep;
  QComboBox* m_accelRange;
};

}  // namespace footnav::ui
