#include "ui/settings_dialog.hpp"

#include "nav/config_json.hpp"

#include <nlohmann/json.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>

#include <cmath>
#include <exception>
#include <limits>

namespace footnav::ui {
namespace {

/// A spin box that shows any magnitude in %g (1e-05, 30000, 0.97) and accepts
/// typed scientific notation, so one editor serves noise densities and gates.
class ScientificSpinBox : public QDoubleSpinBox {
 public:
  explicit ScientificSpinBox(QWidget* parent) : QDoubleSpinBox(parent) {
    setDecimals(323);  // round() must keep every bit; the text is %g anyway
    setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    setKeyboardTracking(false);
    setMinimumWidth(110);
  }
  [[nodiscard]] QString textFromValue(double v) const override {
    return locale().toString(v, 'g', 8);
  }
  [[nodiscard]] double valueFromText(const QString& text) const override {
    bool ok = false;
    const double v = locale().toDouble(text.trimmed(), &ok);
    return ok ? v : value();
  }
  QValidator::State validate(QString& text, int& /*pos*/) const override {
    const QString t = text.trimmed();
    if (t.isEmpty() || t == QLatin1String("-") || t.endsWith(QLatin1Char('e')) ||
        t.endsWith(QLatin1Char('E')) || t.endsWith(QLatin1String("e-")))
      return QValidator::Intermediate;
    bool ok = false;
    const double v = locale().toDouble(t, &ok);
    if (!ok) return QValidator::Invalid;
    return v >= minimum() && v <= maximum() ? QValidator::Acceptable : QValidator::Intermediate;
  }
};

QString number(double v) { return QString::number(v, 'g', 8); }

}  // namespace

/// Adds rows "label | editor | unit | default: X" plus a one-line
/// explanation under each, to one tab; registers each field.
class SettingsTab {
 public:
  SettingsTab(QTabWidget* tabs, const QString& title, std::vector<SettingsDialog::Field>* fields,
              QWidget* owner)
      : m_fields(fields), m_owner(owner) {
    auto* scroll = new QScrollArea(tabs);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* page = new QWidget(scroll);
    m_grid = new QGridLayout(page);
    m_grid->setColumnStretch(4, 1);
    m_grid->setHorizontalSpacing(12);
    scroll->setWidget(page);
    tabs->addTab(scroll, title);
  }
  ~SettingsTab() { m_grid->setRowStretch(m_row, 1); }
  SettingsTab(const SettingsTab&) = delete;
  SettingsTab& operator=(const SettingsTab&) = delete;

  void section(const QString& title) {
    auto* l = new QLabel(QStringLiteral("<b>%1</b>").arg(title.toHtmlEscaped()));
    m_grid->addWidget(l, m_row++, 0, 1, 5);
  }

  template <typename Access>
  void real(const QString& key, const QString& label, const QString& unit, const QString& help,
            Access access, double lo, double hi) {
    auto* box = new ScientificSpinBox(m_owner);
    box->setRange(lo, hi);
    const double def = access(m_defaults);
    add(
        key, label, unit, help, number(def), box,
        [box, access](const PipelineConfig& c) {
          box->setValue(access(const_cast<PipelineConfig&>(c)));
        },
        [box, access](PipelineConfig& c) { access(c) = box->value(); });
  }

  template <typename Access>
  void integer(const QString& key, const QString& label, const QString& unit, const QString& help,
               Access access, int lo, int hi) {
    auto* box = new QSpinBox(m_owner);
    box->setRange(lo, hi);
    const int def = access(m_defaults);
    add(
        key, label, unit, help, QString::number(def), box,
        [box, access](const PipelineConfig& c) {
          box->setValue(access(const_cast<PipelineConfig&>(c)));
        },
        [box, access](PipelineConfig& c) { access(c) = box->value(); });
  }

  template <typename Access>
  void flag(const QString& key, const QString& label, const QString& help, Access access) {
    auto* box = new QCheckBox(m_owner);
    const bool def = access(m_defaults);
    add(
        key, label, QString(), help, def ? SettingsDialog::tr("on") : SettingsDialog::tr("off"),
        box,
        [box, access](const PipelineConfig& c) {
          box->setChecked(access(const_cast<PipelineConfig&>(c)));
        },
        [box, access](PipelineConfig& c) { access(c) = box->isChecked(); });
  }

  /// A string parameter with a fixed set of values (value, shown text).
  template <typename Access>
  void choice(const QString& key, const QString& label, const QString& help, Access access,
              const QList<QPair<QString, QString>>& values) {
    auto* box = new QComboBox(m_owner);
    QString defText;
    const QString def = QString::fromStdString(access(m_defaults));
    for (const auto& [value, text] : values) {
      box->addItem(text, value);
      if (value == def) defText = text;
    }
    add(
        key, label, QString(), help, defText, box,
        [box, access](const PipelineConfig& c) {
          const QString v = QString::fromStdString(access(const_cast<PipelineConfig&>(c)));
          int i = box->findData(v);
          if (i < 0) {  // a value from a profile the list does not know: keep it
            box->addItem(v, v);
            i = box->count() - 1;
          }
          box->setCurrentIndex(i);
        },
        [box, access](PipelineConfig& c) {
          access(c) = box->currentData().toString().toStdString();
        });
  }

  /// Registers an editor that is not a parameter row (the detector type).
  void add(const QString& key, const QString& label, const QString& unit, const QString& help,
           const QString& defaultText, QWidget* editor,
           std::function<void(const PipelineConfig&)> show,
           std::function<void(PipelineConfig&)> take) {
    editor->setObjectName(key);
    const QString tip = SettingsDialog::tr("%1\nDefault: %2 %3\nProfile key: %4")
                            .arg(help, defaultText, unit, key)
                            .trimmed();
    editor->setToolTip(tip);
    auto* name = new QLabel(label, m_owner);
    name->setBuddy(editor);
    name->setToolTip(tip);
    auto* unitLabel = new QLabel(unit, m_owner);
    auto* defLabel = new QLabel(SettingsDialog::tr("default: %1").arg(defaultText), m_owner);
    defLabel->setObjectName(key + QStringLiteral(".default"));
    defLabel->setStyleSheet(QStringLiteral("color: palette(mid);"));
    auto* helpLabel = new QLabel(help, m_owner);
    helpLabel->setStyleSheet(QStringLiteral("color: palette(dark);"));
    m_grid->addWidget(name, m_row, 0);
    m_grid->addWidget(editor, m_row, 1);
    m_grid->addWidget(unitLabel, m_row, 2);
    m_grid->addWidget(defLabel, m_row, 3);
    ++m_row;
    m_grid->addWidget(helpLabel, m_row++, 0, 1, 5);
    m_fields->push_back({key, editor, std::move(show), std::move(take)});
  }

 private:
  std::vector<SettingsDialog::Field>* m_fields;
  QWidget* m_owner;
  QGridLayout* m_grid = nullptr;
  int m_row = 0;
  PipelineConfig m_defaults;
};

SettingsDialog::SettingsDialog(const PipelineConfig& cfg, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Settings"));
  auto* layout = new QVBoxLayout(this);
  m_tabs = new QTabWidget(this);
  layout->addWidget(m_tabs);
  buildTabs();

  auto* langRow = new QHBoxLayout;
  auto* langLabel = new QLabel(tr("Language:"), this);
  m_language = new QComboBox(this);
  m_language->setObjectName(QStringLiteral("language"));
  m_language->addItem(tr("System"), QString());
  // Each language is named in itself, so a user who cannot read the current
  // one still finds theirs.
  m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
  m_language->addItem(QStringLiteral("简体中文"), QStringLiteral("zh_CN"));
  m_language->setToolTip(tr("The window's language; takes effect when applied."));
  langLabel->setBuddy(m_language);
  langRow->addWidget(langLabel);
  langRow->addWidget(m_language);
  langRow->addStretch(1);
  layout->addLayout(langRow);

  auto* buttons =
      new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Apply |
                               QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults,
                           this);
  buttons->button(QDialogButtonBox::RestoreDefaults)->setText(tr("Reset to defaults"));
  auto* load = buttons->addButton(tr("Load profile…"), QDialogButtonBox::ActionRole);
  auto* save = buttons->addButton(tr("Save profile…"), QDialogButtonBox::ActionRole);
  load->setObjectName(QStringLiteral("loadProfile"));
  save->setObjectName(QStringLiteral("saveProfile"));
  layout->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    apply();
    accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(buttons->button(QDialogButtonBox::Apply), &QPushButton::clicked, this,
          &SettingsDialog::apply);
  connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
          &SettingsDialog::resetToDefaults);
  connect(load, &QPushButton::clicked, this, &SettingsDialog::onLoad);
  connect(save, &QPushButton::clicked, this, &SettingsDialog::onSave);
  setConfig(cfg);
  resize(820, 640);
}

void SettingsDialog::buildTabs() {
  constexpr double kBig = 1e12;
  const double kInf = std::numeric_limits<double>::max();
  {
    SettingsTab t(m_tabs, tr("General"), &m_fields, this);
    t.section(tr("Time and gravity"));
    t.real(
        "gravity", tr("Gravity g"), tr("m/s²"),
        tr("Local gravity, the same value in the detector and the mechanization."),
        [](PipelineConfig& c) -> double& { return c.gravity; }, 1.0, 100.0);
    t.real(
        "dtMinFactor", tr("Irregular step below"), tr("× period"),
        tr("A step shorter than this many nominal periods is counted as irregular."),
        [](PipelineConfig& c) -> double& { return c.dtMinFactor; }, 0.0, 1.0);
    t.real(
        "dtMaxFactor", tr("Irregular step above"), tr("× period"),
        tr("A step longer than this many nominal periods is counted as irregular (lost samples)."),
        [](PipelineConfig& c) -> double& { return c.dtMaxFactor; }, 1.0, 1000.0);
    t.real(
        "maxStepSeconds", tr("Longest integrated step"), tr("s"),
        tr("A longer step, short of a gap, is integrated as this long."),
        [](PipelineConfig& c) -> double& { return c.maxStepSeconds; }, 1e-3, 60.0);
    t.real(
        "gapSeconds", tr("Gap in the data"), tr("s"),
        tr("A longer step (lost rows, a reconnect) is never integrated: the estimators hold until "
           "the next stance and resume there."),
        [](PipelineConfig& c) -> double& { return c.gapSeconds; }, 1e-3, 60.0);
    t.real(
        "gapSpeedSigma", tr("Gap speed uncertainty"), tr("m/s"),
        tr("Walking-speed uncertainty that widens the position covariance over a gap."),
        [](PipelineConfig& c) -> double& { return c.gapSpeedSigma; }, 0.0, 10.0);
    t.real(
        "gapYawRateSigma", tr("Gap heading uncertainty"), tr("rad/s"),
        tr("Heading uncertainty gained per second of gap."),
        [](PipelineConfig& c) -> double& { return c.gapYawRateSigma; }, 0.0, 10.0);
    t.section(tr("Initial alignment"));
    t.real(
        "alignment.maxSeconds", tr("Longest still interval"), tr("s"),
        tr("At most this much of the first still period is averaged for roll, pitch and bias."),
        [](PipelineConfig& c) -> double& { return c.alignment.maxSeconds; }, 0.01, 600.0);
    t.real(
        "alignment.minSeconds", tr("Shortest still interval"), tr("s"),
        tr("With less stillness than this the walk starts moving without a full alignment."),
        [](PipelineConfig& c) -> double& { return c.alignment.minSeconds; }, 0.0, 600.0);
    t.real(
        "alignment.motionGyro", tr("Motion threshold"), tr("rad/s"),
        tr("An angular rate above this ends the initial still period."),
        [](PipelineConfig& c) -> double& { return c.alignment.motionGyro; }, 0.0, 100.0);
    t.flag("alignment.gyroBias", tr("Initial gyro bias from stillness"),
           tr("Take the mean gyro reading of the still period as the initial gyro bias."),
           [](PipelineConfig& c) -> bool& { return c.alignment.gyroBias; });
    t.real(
        "alignment.declinationDeg", tr("Magnetic declination"), tr("deg"),
        tr("Angle from true to magnetic north, east positive; turns magnetic heading into true."),
        [](PipelineConfig& c) -> double& { return c.alignment.declinationDeg; }, -180.0, 180.0);
    t.real(
        "alignment.quietSigma", tr("Quiet start test"), tr("σ"),
        tr("The still window ends where the rate leaves this many spreads of its first part (0: "
           "the whole window)."),
        [](PipelineConfig& c) -> double& { return c.alignment.quietSigma; }, 0.0, 1000.0);
    t.real(
        "alignment.quietFloor", tr("Quiet start floor"), tr("rad/s"),
        tr("The quiet start test never fires below this rate deviation."),
        [](PipelineConfig& c) -> double& { return c.alignment.quietFloor; }, 0.0, 10.0);
    t.real(
        "alignment.quietGuardSeconds", tr("Quiet start guard"), tr("s"),
        tr("Dropped before the first motion the quiet start test finds."),
        [](PipelineConfig& c) -> double& { return c.alignment.quietGuardSeconds; }, 0.0, 10.0);
  }
  {
    SettingsTab t(m_tabs, tr("Attitude fusion"), &m_fields, this);
    t.real(
        "fusion.kp", tr("Proportional gain Kp"), tr("1/s"),
        tr("Mahony filter proportional gain, about 1 / time constant of the correction."),
        [](PipelineConfig& c) -> double& { return c.fusion.kp; }, 0.0, 1000.0);
    t.real(
        "fusion.ki", tr("Integral gain Ki"), tr("1/s²"),
        tr("Mahony filter integral gain: how fast the gyro bias estimate follows."),
        [](PipelineConfig& c) -> double& { return c.fusion.ki; }, 0.0, 1000.0);
    t.real(
        "fusion.integralMax", tr("Integral clamp"), tr("rad/s"),
        tr("Anti-windup limit of the integral (gyro bias) term."),
        [](PipelineConfig& c) -> double& { return c.fusion.integralMax; }, 0.0, 10.0);
    t.real(
        "fusion.accGate", tr("Accelerometer gate"), tr("m/s²"),
        tr("Correct from the accelerometer only while ||f| − g| is below this."),
        [](PipelineConfig& c) -> double& { return c.fusion.accGate; }, 0.0, 100.0);
    t.real(
        "fusion.gyroGate", tr("Gyroscope gate"), tr("rad/s"),
        tr("And only while the angular rate is below this."),
        [](PipelineConfig& c) -> double& { return c.fusion.gyroGate; }, 0.0, 100.0);
    t.flag("fusion.stanceOnly", tr("Correct in stance only"),
           tr("Apply the accelerometer correction only when the detector says the foot is still."),
           [](PipelineConfig& c) -> bool& { return c.fusion.stanceOnly; });
    t.flag("fusion.useMagnetometer", tr("Use the magnetometer"),
           tr("Correct yaw from the tilt-compensated magnetometer where the log has one."),
           [](PipelineConfig& c) -> bool& { return c.fusion.useMagnetometer; });
    t.real(
        "fusion.magWeight", tr("Magnetometer weight"), QString(),
        tr("Weight w_m of the magnetometer's yaw correction."),
        [](PipelineConfig& c) -> double& { return c.fusion.magWeight; }, 0.0, 100.0);
  }
  {
    SettingsTab t(m_tabs, tr("Detector"), &m_fields, this);
    auto* type = new QComboBox(this);
    type->addItem(tr("Multi-condition (C1–C3)"), QStringLiteral("multi-condition"));
    type->addItem(tr("SHOE (GLRT)"), QStringLiteral("shoe"));
    t.add(
        "detector.type", tr("Detector"), QString(),
        tr("Which zero-velocity detector decides stance."), type->itemText(0), type,
        [type](const PipelineConfig& c) {
          type->setCurrentIndex(c.detector.type == DetectorType::Shoe ? 1 : 0);
        },
        [type](PipelineConfig& c) {
          c.detector.type =
              type->currentIndex() == 1 ? DetectorType::Shoe : DetectorType::MultiCondition;
        });
    t.section(tr("Multi-condition detector"));
    t.real(
        "detector.accMin", tr("|a| lower bound T_a,min"), tr("m/s²"),
        tr("Condition C1: stance needs the specific force magnitude above this."),
        [](PipelineConfig& c) -> double& { return c.detector.accMin; }, 0.0, 100.0);
    t.real(
        "detector.accMax", tr("|a| upper bound T_a,max"), tr("m/s²"),
        tr("Condition C1: and below this."),
        [](PipelineConfig& c) -> double& { return c.detector.accMax; }, 0.0, 100.0);
    t.real(
        "detector.varianceWindow", tr("Variance window"), tr("s"),
        tr("Length of the centred window over which the |a| variance is taken."),
        [](PipelineConfig& c) -> double& { return c.detector.varianceWindow; }, 0.0, 10.0);
    t.real(
        "detector.accVarMax", tr("|a| variance threshold T_σa"), tr("(m/s²)²"),
        tr("Condition C2: stance needs the windowed variance of |a| below this."),
        [](PipelineConfig& c) -> double& { return c.detector.accVarMax; }, 0.0, 1000.0);
    t.real(
        "detector.gyroMax", tr("Angular rate threshold T_ω"), tr("rad/s"),
        tr("Condition C3: stance needs |ω| below this (0.87 rad/s = 50 deg/s)."),
        [](PipelineConfig& c) -> double& { return c.detector.gyroMax; }, 0.0, 100.0);
    t.real(
        "detector.medianWindow", tr("Median filter window"), tr("s"),
        tr("The binary stance decision is median-filtered over this long."),
        [](PipelineConfig& c) -> double& { return c.detector.medianWindow; }, 0.0, 10.0);
    t.real(
        "detector.minStance", tr("Shortest stance"), tr("s"),
        tr("Stance runs shorter than this are dropped."),
        [](PipelineConfig& c) -> double& { return c.detector.minStance; }, 0.0, 10.0);
    t.section(tr("SHOE detector"));
    t.real(
        "detector.shoeWindow", tr("SHOE window W"), tr("s"),
        tr("Length of the window of the generalised likelihood ratio test."),
        [](PipelineConfig& c) -> double& { return c.detector.shoeWindow; }, 0.0, 10.0);
    t.real(
        "detector.shoeSigmaAcc", tr("SHOE σ_a"), tr("m/s²"),
        tr("Accelerometer noise weight of the SHOE statistic."),
        [](PipelineConfig& c) -> double& { return c.detector.shoeSigmaAcc; }, 0.0, 100.0);
    t.real(
        "detector.shoeSigmaGyro", tr("SHOE σ_ω"), tr("rad/s"),
        tr("Gyroscope noise weight of the SHOE statistic (0.1 deg/s by default)."),
        [](PipelineConfig& c) -> double& { return c.detector.shoeSigmaGyro; }, 0.0, 100.0);
    t.real(
        "detector.shoeGamma", tr("SHOE threshold γ"), QString(),
        tr("Stance while the SHOE statistic stays below this."),
        [](PipelineConfig& c) -> double& { return c.detector.shoeGamma; }, 0.0, kBig);
    t.section(tr("Adaptive threshold"));
    t.flag("detector.adaptive", tr("Adapt to the walk"),
           tr("Scale the thresholds by tau from the quietest window of the last stride."),
           [](PipelineConfig& c) -> bool& { return c.detector.adaptive; });
    t.real(
        "detector.adaptWindow", tr("Adaptation window"), tr("s"),
        tr("Searched for the quietest window; at least one stride."),
        [](PipelineConfig& c) -> double& { return c.detector.adaptWindow; }, 0.01, 60.0);
    t.real(
        "detector.adaptQuietSeconds", tr("Quietest window"), tr("s"),
        tr("Length of the quietest window whose level sets tau."),
        [](PipelineConfig& c) -> double& { return c.detector.adaptQuietSeconds; }, 0.001, 10.0);
    t.real(
        "detector.adaptGain", tr("Adaptation gain"), tr("×"),
        tr("tau = this times the quiet level (never below 1)."),
        [](PipelineConfig& c) -> double& { return c.detector.adaptGain; }, 0.0, 100.0);
    t.real(
        "detector.adaptMax", tr("Largest adapted tau"), tr("×"),
        tr("The adapted thresholds never exceed this many times the fixed ones."),
        [](PipelineConfig& c) -> double& { return c.detector.adaptMax; }, 1.0, 1000.0);
    t.flag("detector.watchdog", tr("Stance watchdog"),
           tr("Raise tau while the foot walks without an accepted stance."),
           [](PipelineConfig& c) -> bool& { return c.detector.watchdog; });
    t.real(
        "detector.watchdogStrides", tr("Watchdog after"), tr("strides"),
        tr("Stride periods without stance before the watchdog acts."),
        [](PipelineConfig& c) -> double& { return c.detector.watchdogStrides; }, 0.1, 100.0);
    t.real(
        "detector.watchdogBoost", tr("Watchdog boost"), tr("×"),
        tr("Factor tau is raised by at each action."),
        [](PipelineConfig& c) -> double& { return c.detector.watchdogBoost; }, 1.0, 100.0);
    t.real(
        "detector.watchdogMax", tr("Watchdog largest tau"), tr("×"),
        tr("The watchdog never raises tau above this."),
        [](PipelineConfig& c) -> double& { return c.detector.watchdogMax; }, 1.0, 1000.0);
    t.real(
        "detector.gaitGyro", tr("Gait rate"), tr("rad/s"),
        tr("Peak rate of the last window above which the foot is taken to be walking."),
        [](PipelineConfig& c) -> double& { return c.detector.gaitGyro; }, 0.0, 1000.0);
  }
  {
    SettingsTab t(m_tabs, tr("KF"), &m_fields, this);
    t.section(tr("Process noise densities"));
    t.real(
        "kf.noise.accNoise", tr("Accelerometer noise σ_a"), tr("m/s²/√Hz"),
        tr("White noise density of the specific force."),
        [](PipelineConfig& c) -> double& { return c.kf.noise.accNoise; }, 0.0, kInf);
    t.real(
        "kf.noise.gyroNoise", tr("Gyroscope noise σ_g"), tr("rad/s/√Hz"),
        tr("White noise density of the angular rate."),
        [](PipelineConfig& c) -> double& { return c.kf.noise.gyroNoise; }, 0.0, kInf);
    t.real(
        "kf.noise.accBiasWalk", tr("Accelerometer bias walk σ_ba"), tr("m/s²/√s"),
        tr("Random-walk density of the accelerometer bias."),
        [](PipelineConfig& c) -> double& { return c.kf.noise.accBiasWalk; }, 0.0, kInf);
    t.real(
        "kf.noise.gyroBiasWalk", tr("Gyroscope bias walk σ_bg"), tr("rad/s/√s"),
        tr("Random-walk density of the gyroscope bias."),
        [](PipelineConfig& c) -> double& { return c.kf.noise.gyroBiasWalk; }, 0.0, kInf);
    t.section(tr("Initial uncertainty (standard deviations)"));
    t.real(
        "kf.initial.position", tr("Position"), tr("m"), tr("Initial position uncertainty."),
        [](PipelineConfig& c) -> double& { return c.kf.initial.position; }, 0.0, kInf);
    t.real(
        "kf.initial.velocity", tr("Velocity"), tr("m/s"), tr("Initial velocity uncertainty."),
        [](PipelineConfig& c) -> double& { return c.kf.initial.velocity; }, 0.0, kInf);
    t.real(
        "kf.initial.attitudeDeg", tr("Attitude"), tr("deg"),
        tr("Initial roll, pitch and yaw uncertainty."),
        [](PipelineConfig& c) -> double& { return c.kf.initial.attitudeDeg; }, 0.0, 360.0);
    t.real(
        "kf.initial.accBias", tr("Accelerometer bias"), tr("m/s²"),
        tr("Initial accelerometer bias uncertainty."),
        [](PipelineConfig& c) -> double& { return c.kf.initial.accBias; }, 0.0, kInf);
    t.real(
        "kf.initial.gyroBiasDeg", tr("Gyroscope bias"), tr("deg/s"),
        tr("Initial gyroscope bias uncertainty."),
        [](PipelineConfig& c) -> double& { return c.kf.initial.gyroBiasDeg; }, 0.0, kInf);
    t.section(tr("Measurements"));
    t.real(
        "kf.sigmaZupt", tr("Zero-velocity noise σ_zv"), tr("m/s"),
        tr("Standard deviation of the zero-velocity measurement in stance."),
        [](PipelineConfig& c) -> double& { return c.kf.sigmaZupt; }, 0.0, kInf);
    t.flag("kf.positionHold", tr("Position hold in stance"),
           tr("Add a pseudo-measurement that the foot does not move during a stance."),
           [](PipelineConfig& c) -> bool& { return c.kf.positionHold; });
    t.real(
        "kf.sigmaPositionHold", tr("Position hold noise"), tr("m"),
        tr("Standard deviation of the position hold pseudo-measurement."),
        [](PipelineConfig& c) -> double& { return c.kf.sigmaPositionHold; }, 0.0, kInf);
    t.flag("kf.headingConsider", tr("Heading as consider state"),
           tr("Zero-velocity updates leave yaw and the vertical gyro bias alone (Schmidt)."),
           [](PipelineConfig& c) -> bool& { return c.kf.headingConsider; });
    t.flag("kf.zaru", tr("Zero angular-rate update"),
           tr("In stance, also measure that the angular rate is zero (observes the gyro bias)."),
           [](PipelineConfig& c) -> bool& { return c.kf.zaru; });
    t.real(
        "kf.sigmaZaru", tr("Zero angular-rate noise"), tr("rad/s"),
        tr("Standard deviation of the zero angular-rate measurement."),
        [](PipelineConfig& c) -> double& { return c.kf.sigmaZaru; }, 0.0, kInf);
    t.real(
        "kf.zaruGyroMax", tr("Zero angular-rate gate"), tr("rad/s"),
        tr("Only while the bias-corrected rate is below this (the foot not turning); 0 always."),
        [](PipelineConfig& c) -> double& { return c.kf.zaruGyroMax; }, 0.0, 1000.0);
    t.real(
        "kf.zaruHz", tr("Zero angular-rate updates"), tr("Hz"),
        tr("Accepted samples are averaged into this many updates a second; 0 updates at each."),
        [](PipelineConfig& c) -> double& { return c.kf.zaruHz; }, 0.0, 100000.0);
    t.real(
        "kf.innovationClip", tr("Innovation clip"), tr("σ"),
        tr("Limit |v_i| to this many sqrt(S_ii); 0 turns clipping off (the paper's KF)."),
        [](PipelineConfig& c) -> double& { return c.kf.innovationClip; }, 0.0, 1000.0);
  }
  {
    SettingsTab t(m_tabs, tr("OEKF"), &m_fields, this);
    t.section(tr("Adaptive measurement noise (Sage-Husa)"));
    t.flag("oekf.sageHusa", tr("Estimate R (Sage-Husa)"),
           tr("Estimate the zero-velocity noise R from the innovations."),
           [](PipelineConfig& c) -> bool& { return c.oekf.sageHusa; });
    t.real(
        "oekf.b", tr("Forgetting factor b"), QString(),
        tr("Forgetting factor of the weights d_k; closer to 1 remembers longer."),
        [](PipelineConfig& c) -> double& { return c.oekf.b; }, 0.0, 1.0);
    t.real(
        "oekf.rMin", tr("R lower clamp"), tr("(m/s)²"),
        tr("The estimated R diagonal never goes below this."),
        [](PipelineConfig& c) -> double& { return c.oekf.rMin; }, 0.0, kInf);
    t.real(
        "oekf.rMax", tr("R upper clamp"), tr("(m/s)²"),
        tr("The estimated R diagonal never goes above this."),
        [](PipelineConfig& c) -> double& { return c.oekf.rMax; }, 0.0, kInf);
    t.integer(
        "oekf.skipFirstUpdates", tr("Updates skipped per stance"), tr("updates"),
        tr("The first updates of each stance are not used to estimate R."),
        [](PipelineConfig& c) -> int& { return c.oekf.skipFirstUpdates; }, 0, 1000);
    t.section(tr("Outlier test"));
    t.flag("oekf.outlierTest", tr("Outlier test"),
           tr("Innovation orthogonality test with an activation weight per component."),
           [](PipelineConfig& c) -> bool& { return c.oekf.outlierTest; });
    t.flag("oekf.inflateNoise", tr("Weight acts on R"),
           tr("On: R_ii / f_i² with the optimal gain; off: the gain is scaled (a Huber limiter)."),
           [](PipelineConfig& c) -> bool& { return c.oekf.inflateNoise; });
    t.real(
        "oekf.kappa", tr("Gate κ"), tr("σ"),
        tr("Outlier gate in standard deviations: ε_i = (κ² − 1) G_i."),
        [](PipelineConfig& c) -> double& { return c.oekf.kappa; }, 0.0, 1000.0);
    t.section(tr("Divergence test and strong tracking"));
    t.flag("oekf.divergenceTest", tr("Divergence test"),
           tr("Covariance matching test; on divergence the covariance is faded."),
           [](PipelineConfig& c) -> bool& { return c.oekf.divergenceTest; });
    t.real(
        "oekf.lambda", tr("Reserve coefficient λ"), QString(),
        tr("Divergence when vᵀv > λ tr(S); must lie between (κ² + 2)/3 and κ² to fire."),
        [](PipelineConfig& c) -> double& { return c.oekf.lambda; }, 0.0, 1e6);
    t.real(
        "oekf.rho", tr("Forgetting factor ρ"), QString(),
        tr("Forgetting of the innovation covariance V_k."),
        [](PipelineConfig& c) -> double& { return c.oekf.rho; }, 0.0, 1.0);
    t.real(
        "oekf.beta", tr("Softening factor β"), QString(),
        tr("Softening factor of the fading factor; larger fades less."),
        [](PipelineConfig& c) -> double& { return c.oekf.beta; }, 0.0, 1e6);
    t.real(
        "oekf.muMax", tr("Fading factor cap μ_max"), QString(),
        tr("The fading factor never exceeds this."),
        [](PipelineConfig& c) -> double& { return c.oekf.muMax; }, 1.0, 1e6);
    t.flag("oekf.fadeVelocityOnly", tr("Fade velocity only"),
           tr("Fade the velocity block only; off fades position, velocity, roll and pitch."),
           [](PipelineConfig& c) -> bool& { return c.oekf.fadeVelocityOnly; });
    t.flag("oekf.trustOnDivergence", tr("Trust the measurement on divergence"),
           tr("On divergence use the unclipped innovation (all weights 1)."),
           [](PipelineConfig& c) -> bool& { return c.oekf.trustOnDivergence; });
    t.section(tr("Slide test"));
    t.flag("oekf.slideTest", tr("Slide test"),
           tr("A foot sliding in stance: innovations that point one way while the IMU sees the "
              "foot accelerate. The OEKF then rolls back and coasts on the INS."),
           [](PipelineConfig& c) -> bool& { return c.oekf.slideTest; });
    t.real(
        "oekf.slideOnsetSeconds", tr("Test window"), tr("s"),
        tr("The innovations of this long a window are summed and tested together."),
        [](PipelineConfig& c) -> double& { return c.oekf.slideOnsetSeconds; }, 0.0, 10.0);
    t.real(
        "oekf.slideSigma", tr("Slide threshold"), tr("σ"),
        tr("The window's sum, in its standard deviations, that makes a slide."),
        [](PipelineConfig& c) -> double& { return c.oekf.slideSigma; }, 0.0, 1000.0);
    t.real(
        "oekf.slideMaxSeconds", tr("Longest coast"), tr("s"),
        tr("After coasting this long the zero-velocity updates resume."),
        [](PipelineConfig& c) -> double& { return c.oekf.slideMaxSeconds; }, 0.0, 100.0);
    t.real(
        "oekf.slideAcc", tr("Acceleration of a moving foot"), tr("m/s²"),
        tr("Horizontal acceleration above this shows the foot moving."),
        [](PipelineConfig& c) -> double& { return c.oekf.slideAcc; }, 0.0, 1000.0);
    t.real(
        "oekf.slideRefractorySeconds", tr("Slide refractory time"), tr("s"),
        tr("No second slide is called within this time of one (a slide is rare)."),
        [](PipelineConfig& c) -> double& { return c.oekf.slideRefractorySeconds; }, 0.0, 3600.0);
  }
  {
    SettingsTab t(m_tabs, tr("Magnetometer"), &m_fields, this);
    t.flag("magAiding.enabled", tr("Heading aiding"),
           tr("Correct KF and OEKF heading from the magnetometer in stance (only with a "
              "magnetometer)."),
           [](PipelineConfig& c) -> bool& { return c.magAiding.enabled; });
    t.real(
        "magAiding.sigmaDeg", tr("Heading noise"), tr("deg"),
        tr("Standard deviation of the magnetic heading measurement."),
        [](PipelineConfig& c) -> double& { return c.magAiding.sigmaDeg; }, 0.0, 180.0);
    t.real(
        "magAiding.fieldTolerance", tr("Field magnitude tolerance"), tr("× reference"),
        tr("Refuse readings whose |m| differs from the reference by more than this fraction."),
        [](PipelineConfig& c) -> double& { return c.magAiding.fieldTolerance; }, 0.0, 10.0);
    t.real(
        "magAiding.dipToleranceDeg", tr("Dip tolerance"), tr("deg"),
        tr("Refuse readings whose dip angle differs from the reference by more than this."),
        [](PipelineConfig& c) -> double& { return c.magAiding.dipToleranceDeg; }, 0.0, 180.0);
    t.real(
        "magAiding.innovationGateDeg", tr("Heading innovation gate"), tr("deg"),
        tr("Refuse heading corrections larger than this."),
        [](PipelineConfig& c) -> double& { return c.magAiding.innovationGateDeg; }, 0.0, 180.0);
    t.real(
        "magAiding.minStanceSeconds", tr("Stance before aiding"), tr("s"),
        tr("Aid only after the stance has lasted this long."),
        [](PipelineConfig& c) -> double& { return c.magAiding.minStanceSeconds; }, 0.0, 60.0);
  }
  {
    SettingsTab t(m_tabs, tr("Prefilter"), &m_fields, this);
    t.section(tr("Impulse rejection"));
    t.flag("impulse.enabled", tr("Reject impulses"),
           tr("A single sample between two still ones that stands off their mean is a glitch; "
              "it is replaced by that mean."),
           [](PipelineConfig& c) -> bool& { return c.impulse.enabled; });
    t.real(
        "impulse.stillAcc", tr("Still: | |a| − g | below"), tr("m/s²"),
        tr("A neighbour is still when its specific force is this close to g."),
        [](PipelineConfig& c) -> double& { return c.impulse.stillAcc; }, 0.0, 1000.0);
    t.real(
        "impulse.stillGyro", tr("Still: |ω| below"), tr("rad/s"),
        tr("And its angular rate below this."),
        [](PipelineConfig& c) -> double& { return c.impulse.stillGyro; }, 0.0, 1000.0);
    t.real(
        "impulse.acc", tr("Accelerometer impulse above"), tr("m/s²"),
        tr("A sample this far from its neighbours' mean is an impulse."),
        [](PipelineConfig& c) -> double& { return c.impulse.acc; }, 0.0, 1000.0);
    t.real(
        "impulse.gyro", tr("Gyroscope impulse above"), tr("rad/s"),
        tr("Or with an angular rate this far from theirs."),
        [](PipelineConfig& c) -> double& { return c.impulse.gyro; }, 0.0, 1000.0);
    t.section(tr("Wavelet denoising"));
    t.flag("prefilter.enabled", tr("Wavelet denoising"),
           tr("Denoise accelerometer and gyroscope before the pipeline (off by default)."),
           [](PipelineConfig& c) -> bool& { return c.prefilter.enabled; });
    QList<QPair<QString, QString>> wavelets;
    for (int i = 1; i <= 20; ++i)
      wavelets.append({QStringLiteral("db%1").arg(i), QStringLiteral("db%1").arg(i)});
    for (int i = 2; i <= 10; ++i)
      wavelets.append({QStringLiteral("sym%1").arg(i), QStringLiteral("sym%1").arg(i)});
    t.choice(
        "prefilter.wavelet", tr("Wavelet"), tr("Daubechies or symlet filter of the transform."),
        [](PipelineConfig& c) -> std::string& { return c.prefilter.wavelet; }, wavelets);
    t.integer(
        "prefilter.level", tr("Decomposition level J"), tr("levels"),
        tr("Number of wavelet levels; 3 or fewer for walking data."),
        [](PipelineConfig& c) -> int& { return c.prefilter.level; }, 1, 12);
    t.choice("prefilter.threshold", tr("Threshold rule"),
             tr("How the detail-coefficient threshold is chosen."),
             [](PipelineConfig& c) -> std::string& { return c.prefilter.threshold; },
             {{"rigrsure", tr("rigrsure (Stein's unbiased risk)")},
              {"heursure", tr("heursure (heuristic SURE)")},
              {"sqtwolog", tr("sqtwolog (universal)")},
              {"minimaxi", tr("minimaxi (minimax)")}});
    t.flag("prefilter.soft", tr("Soft thresholding"),
           tr("Shrink coefficients towards zero (soft) instead of cutting them (hard)."),
           [](PipelineConfig& c) -> bool& { return c.prefilter.soft; });
    t.choice("prefilter.scaling", tr("Noise scaling"),
             tr("How the threshold is scaled by the noise level."),
             [](PipelineConfig& c) -> std::string& { return c.prefilter.scaling; },
             {{"one", tr("one (no scaling)")},
              {"sln", tr("sln (first-level noise)")},
              {"mln", tr("mln (level-dependent noise)")}});
    t.real(
        "prefilter.blockSeconds", tr("Live block length"), tr("s"),
        tr("Sliding block of the live variant; sets its delay."),
        [](PipelineConfig& c) -> double& { return c.prefilter.blockSeconds; }, 0.01, 600.0);
  }
}

PipelineConfig SettingsDialog::config() const {
  PipelineConfig cfg;
  for (const Field& f : m_fields) f.take(cfg);
  return cfg;
}

void SettingsDialog::setConfig(const PipelineConfig& cfg) {
  for (const Field& f : m_fields) f.show(cfg);
}

void SettingsDialog::resetToDefaults() { setConfig(PipelineConfig{}); }

bool SettingsDialog::loadProfile(const QString& path, QString* error, QString* warning) {
  PipelineConfig cfg;
  try {
    cfg = loadConfigFile(path.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = tr("The profile was not loaded: %1").arg(QString::fromUtf8(e.what()));
    return false;
  }
  setConfig(cfg);
  const QStringList limited = limitedKeys(cfg);
  if (warning) {
    *warning = limited.isEmpty()
                   ? QString()
                   : tr("%1: these values lie outside the range the dialog accepts and were "
                        "limited to it: %2.")
                         .arg(path, limited.join(QStringLiteral(", ")));
  }
  return true;
}

QStringList SettingsDialog::limitedKeys(const PipelineConfig& cfg) const {
  // Compare leaf by leaf what was asked with what the editors now hold.
  const nlohmann::json want = toJson(cfg), have = toJson(config());
  QStringList out;
  for (const Field& f : m_fields) {
    nlohmann::json::json_pointer p;
    for (const QString& part : f.key.split(QLatin1Char('.'))) p /= part.toStdString();
    if (want.contains(p) && have.contains(p) && want.at(p) != have.at(p)) {
      out << QStringLiteral("%1 %2 → %3")
                 .arg(f.key, QString::fromStdString(want.at(p).dump()),
                      QString::fromStdString(have.at(p).dump()));
    }
  }
  return out;
}

bool SettingsDialog::saveProfile(const QString& path, QString* error) const {
  try {
    saveConfigFile(path.toStdString(), config());
    return true;
  } catch (const std::exception& e) {
    if (error) *error = tr("The profile was not saved: %1").arg(QString::fromUtf8(e.what()));
    return false;
  }
}

QString SettingsDialog::language() const { return m_language->currentData().toString(); }

void SettingsDialog::setLanguage(const QString& code) {
  const int i = m_language->findData(code);
  m_language->setCurrentIndex(i < 0 ? 0 : i);
  m_appliedLanguage = language();
}

QStringList SettingsDialog::keys() const {
  QStringList k;
  for (const Field& f : m_fields) k << f.key;
  return k;
}

QWidget* SettingsDialog::editor(const QString& key) const {
  for (const Field& f : m_fields) {
    if (f.key == key) return f.editor;
  }
  return nullptr;
}

void SettingsDialog::apply() {
  emit applied(config());
  if (language() != m_appliedLanguage) {
    m_appliedLanguage = language();
    emit languageChanged(m_appliedLanguage);
  }
}

void SettingsDialog::onLoad() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load profile"), QString(),
                                                    tr("footnav profiles (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  QString error, warning;
  if (!loadProfile(path, &error, &warning)) {
    QMessageBox::warning(this, tr("Load profile"), error);
  } else if (!warning.isEmpty()) {
    QMessageBox::information(this, tr("Load profile"), warning);
  }
}

void SettingsDialog::onSave() {
  QString path = QFileDialog::getSaveFileName(this, tr("Save profile"), QString(),
                                              tr("footnav profiles (*.json)"));
  if (path.isEmpty()) return;
  if (!path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive)) path += QStringLiteral(".json");
  QString error;
  if (!saveProfile(path, &error)) QMessageBox::warning(this, tr("Save profile"), error);
}

}  // namespace footnav::ui
