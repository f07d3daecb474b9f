#include "ui/link_settings_dialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cstdint>
#include <limits>

namespace footnav::ui {

namespace {

/// A combo box of `rates` (Hz) and "leave as it is" (0), showing `current`.
QComboBox* rateBox(const std::vector<int>& rates, int current, const QString& objectName) {
  auto* box = new QComboBox;
  box->setObjectName(objectName);
  for (int hz : rates) box->addItem(LinkSettingsDialog::tr("%1 Hz").arg(hz), hz);
  box->addItem(LinkSettingsDialog::tr("Leave as it is"), 0);
  const int i = box->findData(current);
  box->setCurrentIndex(i >= 0 ? i : 0);
  return box;
}

}  // namespace

LinkSettingsDialog::LinkSettingsDialog(const app::LinkSettings& s, QWidget* parent)
    : QDialog(parent) {
  setObjectName(QStringLiteral("linkSettingsDialog"));
  setWindowTitle(tr("Link settings"));
  auto* form = new QFormLayout;

  m_startRate = new QSpinBox;
  m_startRate->setObjectName(QStringLiteral("startRate"));
  m_startRate->setRange(0, std::numeric_limits<std::uint16_t>::max());  // as --start-rate
  m_startRate->setSuffix(tr(" Hz"));
  m_startRate->setSpecialValueText(tr("The module's default"));
  m_startRate->setValue(s.startRateHz);
  m_startRate->setToolTip(
      tr("The rate of the FNB1 start command the Commands menu sends on "
         "connect (footnav-cli --start-rate)"));
  form->addRow(tr("FNB1 start rate:"), m_startRate);

  m_xRate = rateBox(link::XImu3Settings::inertialRates(), s.xImu3.inertialHz,
                    QStringLiteral("ximu3Rate"));
  m_xRate->setToolTip(tr("x-IMU3: the inertial rate to set on connect (--ximu3-rate)"));
  form->addRow(tr("x-IMU3 inertial rate:"), m_xRate);
  m_xMagRate = rateBox(link::XImu3Settings::magnetometerRates(), s.xImu3.magnetometerHz,
                       QStringLiteral("ximu3MagRate"));
  m_xMagRate->setToolTip(tr("x-IMU3: the magnetometer rate to set on connect (--ximu3-mag-rate)"));
  form->addRow(tr("x-IMU3 magnetometer rate:"), m_xMagRate);

  m_xForm = new QComboBox;
  m_xForm->setObjectName(QStringLiteral("ximu3Form"));
  m_xForm->addItem(tr("Binary"), true);
  m_xForm->addItem(tr("ASCII"), false);
  m_xForm->setCurrentIndex(m_xForm->findData(s.xImu3.binary));
  m_xForm->setToolTip(tr("x-IMU3: the data messages to ask for (--ximu3-form)"));
  form->addRow(tr("x-IMU3 data messages:"), m_xForm);

  m_xKeep = new QCheckBox(tr("Only identify the device; change none of its settings"));
  m_xKeep->setObjectName(QStringLiteral("ximu3KeepSettings"));
  m_xKeep->setChecked(!s.xImu3.configure);
  m_xKeep->setToolTip(tr("x-IMU3: --ximu3-keep-settings"));
  form->addRow(tr("x-IMU3 settings:"), m_xKeep);

  m_accelRange = new QComboBox;
  m_accelRange->setObjectName(QStringLiteral("accelRange"));
  for (double g : link::XImu3Settings::kAccelRangesG) m_accelRange->addItem(tr("%1 g").arg(g), g);
  m_accelRange->setCurrentIndex(std::max(0, m_accelRange->findData(s.xImu3.accelRangeG)));
  m_accelRange->setToolTip(
      tr("x-IMU3: the accelerometer's range, for the clipping count (--accel-range; 16 g on "
         "units made before 2020)"));
  form->addRow(tr("x-IMU3 accelerometer range:"), m_accelRange);

  auto* note = new QLabel(tr("Applies at the next connect."));
  note->setObjectName(QStringLiteral("appliesNote"));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(note);
  layout->addWidget(buttons);

  connect(m_xKeep, &QCheckBox::toggled, this, &LinkSettingsDialog::updateEnabled);
  updateEnabled();
}

void LinkSettingsDialog::updateEnabled() {
  const bool configure = !m_xKeep->isChecked();
  m_xRate->setEnabled(configure);
  m_xMagRate->setEnabled(configure);
  m_xForm->setEnabled(configure);
}

app::LinkSettings LinkSettingsDialog::settings() const {
  app::LinkSettings s;
  s.startRateHz = static_cast<std::uint16_t>(m_startRate->value());
  s.xImu3.inertialHz = m_xRate->currentData().toInt();
  s.xImu3.magnetometerHz = m_xMagRate->currentData().toInt();
  s.xImu3.binary = m_xForm->currentData().toBool();
  s.xImu3.configure = !m_xKeep->isChecked();
  s.xImu3.accelRangeG = m_accelRange->currentData().toDouble();
  return s;
}

}  // namespace footnav::ui
