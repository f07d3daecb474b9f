#include "ui/settings_dialog.hpp"

#include "nav/config_json.hpp"
#include "nav/param_table.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>

#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <string>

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

/// Enter in an editor whose value was just refused keeps the dialog open:
/// the spin box passes Enter on, and the default button (OK) would close the
/// dialog over the sentence.
template <typename Box>
class KeepOpenOnRefusal : public Box {
 public:
  KeepOpenOnRefusal(QWidget* parent, const int* refusals) : Box(parent), m_refusals(refusals) {}

 protected:
  void keyPressEvent(QKeyEvent* e) override {
    const int before = *m_refusals;
    Box::keyPressEvent(e);
    if (*m_refusals != before) e->accept();
  }

 private:
  const int* m_refusals;
};

QString number(double v) { return QString::number(v, 'g', 8); }

/// The table's text in the window's language ("" stays empty).
QString paramText(const char* english) {
  return *english ? QCoreApplication::translate(kParamTextContext, english) : QString();
}

}  // namespace

/// Adds rows "label | editor | unit | default: X" plus a one-line
/// explanation under each, to one tab; the rows come from nav/param_table.hpp.
class SettingsTab {
 public:
  SettingsTab(QTabWidget* tabs, const QString& title, SettingsDialog* owner) : m_owner(owner) {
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

  /// One parameter's row. The editors take any value of their type: the
  /// dialog checks it against the table's range (SettingsDialog::edited).
  void row(const Param& p) {
    const QString key = QString::fromStdString(p.key);
    QWidget* editor = nullptr;
    QString defaultText;
    switch (p.kind) {
      case ParamKind::Real: {
        auto* box = new KeepOpenOnRefusal<ScientificSpinBox>(m_owner, &m_owner->m_refusals);
        box->setRange(std::numeric_limits<double>::lowest(), std::numeric_limits<double>::max());
        QObject::connect(box, &QDoubleSpinBox::valueChanged, m_owner,
                         [o = m_owner, key](double v) { o->edited(key, v); });
        defaultText = number(std::get<double>(p.defaultValue));
        editor = box;
        break;
      }
      case ParamKind::Integer: {
        auto* box = new KeepOpenOnRefusal<QSpinBox>(m_owner, &m_owner->m_refusals);
        box->setRange(std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
        box->setKeyboardTracking(false);
        QObject::connect(box, &QSpinBox::valueChanged, m_owner,
                         [o = m_owner, key](int v) { o->edited(key, v); });
        defaultText = QString::number(std::get<int>(p.defaultValue));
        editor = box;
        break;
      }
      case ParamKind::Flag: {
        auto* box = new QCheckBox(m_owner);
        QObject::connect(box, &QCheckBox::toggled, m_owner,
                         [o = m_owner, key](bool v) { o->edited(key, v); });
        defaultText =
            std::get<bool>(p.defaultValue) ? SettingsDialog::tr("on") : SettingsDialog::tr("off");
        editor = box;
        break;
      }
      case ParamKind::Choice: {
        auto* box = new QComboBox(m_owner);
        for (const ParamChoice& c : p.choices) {
          const QString value = QString::fromStdString(c.value);
          box->addItem(c.text ? paramText(c.text) : value, value);
          if (c.value == std::get<std::string>(p.defaultValue))
            defaultText = box->itemText(box->count() - 1);
        }
        QObject::connect(box, &QComboBox::currentIndexChanged, m_owner, [o = m_owner, key, box] {
          o->edited(key, box->currentData().toString().toStdString());
        });
        editor = box;
        break;
      }
    }
    const QString unit = paramText(p.unit), help = paramText(p.help);
    editor->setObjectName(key);
    QString tip = SettingsDialog::tr("%1\nDefault: %2 %3\nProfile key: %4")
                      .arg(help, defaultText, unit, key)
                      .trimmed();
    if (p.kind == ParamKind::Real || p.kind == ParamKind::Integer) {
      tip += u'\n' + SettingsDialog::tr("Allowed: %1 %2")
                         .arg(QString::fromStdString(p.rangeText()), unit)
                         .trimmed();
    }
    editor->setToolTip(tip);
    auto* name = new QLabel(paramText(p.label), m_owner);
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
    m_owner->m_fields.push_back({key, editor, &p, p.defaultValue});
  }

 private:
  SettingsDialog* m_owner;
  QGridLayout* m_grid = nullptr;
  int m_row = 0;
};

SettingsDialog::SettingsDialog(const PipelineConfig& cfg, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Settings"));
  auto* layout = new QVBoxLayout(this);
  m_tabs = new QTabWidget(this);
  layout->addWidget(m_tabs);
  buildTabs();
  m_rangeError = new QLabel(this);
  m_rangeError->setObjectName(QStringLiteral("rangeError"));
  m_rangeError->setWordWrap(true);
  m_rangeError->setStyleSheet(QStringLiteral("color: #c62828; font-weight: bold;"));
  m_rangeError->hide();
  layout->addWidget(m_rangeError);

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
  std::unique_ptr<SettingsTab> tab;
  std::string page, section;
  for (const Param& p : paramTable()) {
    if (!tab || p.page != page) {
      tab.reset();  // closes the previous page
      tab = std::make_unique<SettingsTab>(m_tabs, paramText(p.page), this);
      page = p.page;
      section.clear();
    }
    if (p.section != section) {
      section = p.section;
      if (!section.empty()) tab->section(paramText(p.section));
    }
    tab->row(p);
  }
}

PipelineConfig SettingsDialog::config() const {
  PipelineConfig cfg;
  for (const Field& f : m_fields) f.param->set(cfg, f.value);
  return cfg;
}

void SettingsDialog::setConfig(const PipelineConfig& cfg) {
  for (Field& f : m_fields) {
    f.value = f.param->get(cfg);
    showField(f);
  }
  showRangeError(QString());
}

void SettingsDialog::showField(const Field& f) {
  const QSignalBlocker quiet(f.editor);
  if (auto* d = qobject_cast<QDoubleSpinBox*>(f.editor)) {
    d->setValue(std::get<double>(f.value));
  } else if (auto* i = qobject_cast<QSpinBox*>(f.editor)) {
    i->setValue(std::get<int>(f.value));
  } else if (auto* c = qobject_cast<QCheckBox*>(f.editor)) {
    c->setChecked(std::get<bool>(f.value));
  } else if (auto* box = qobject_cast<QComboBox*>(f.editor)) {
    const QString v = QString::fromStdString(std::get<std::string>(f.value));
    int i = box->findData(v);
    if (i < 0) {  // set in code to a value the table does not list: keep it
      box->addItem(v, v);
      i = box->count() - 1;
    }
    box->setCurrentIndex(i);
  }
}

void SettingsDialog::edited(const QString& key, const ParamValue& value) {
  for (Field& f : m_fields) {
    if (f.key != key) continue;
    if (f.param->check(value).empty()) {
      f.value = value;
      if (m_rangeErrorKey == key) showRangeError(QString());
    } else {
      ++m_refusals;
      showRangeError(rangeSentence(*f.param, value, f.value), key);
      showField(f);  // the editor shows the value that stays
    }
    return;
  }
}

QString SettingsDialog::rangeSentence(const Param& p, const ParamValue& typed,
                                      const ParamValue& kept) {
  const QString key = QString::fromStdString(p.key);
  const QString value = QString::fromStdString(formatParamValue(typed));
  const QString stays = QString::fromStdString(formatParamValue(kept));
  const QString unit = paramText(p.unit);
  const double x = std::holds_alternative<int>(typed)      ? std::get<int>(typed)
                   : std::holds_alternative<double>(typed) ? std::get<double>(typed)
                                                           : 0.0;
  if (!std::isfinite(x)) {
    return tr("%1 = %2 is not a finite number: not applied, %1 stays %3.").arg(key, value, stays);
  }
  if (std::isinf(p.max)) {
    return tr("%1 = %2 is below %3 %4: not applied, %1 stays %5.")
        .arg(key, value, QString::fromStdString(formatParamValue(p.min)), unit, stays);
  }
  return tr("%1 = %2 is outside %3..%4 %5: not applied, %1 stays %6.")
      .arg(key, value, QString::fromStdString(formatParamValue(p.min)),
           QString::fromStdString(formatParamValue(p.max)), unit, stays);
}

void SettingsDialog::showRangeError(const QString& sentence, const QString& key) {
  m_rangeErrorKey = sentence.isEmpty() ? QString() : key;
  m_rangeError->setText(sentence);
  m_rangeError->setVisible(!sentence.isEmpty());
}

QString SettingsDialog::rangeError() const { return m_rangeError->text(); }

void SettingsDialog::resetToDefaults() { setConfig(PipelineConfig{}); }

bool SettingsDialog::loadProfile(const QString& path, QString* error) {
  PipelineConfig cfg;
  try {
    cfg = loadConfigFile(path.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = tr("The profile was not loaded: %1").arg(QString::fromUtf8(e.what()));
    return false;
  }
  setConfig(cfg);
  return true;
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
  QString error;
  if (!loadProfile(path, &error)) QMessageBox::warning(this, tr("Load profile"), error);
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
