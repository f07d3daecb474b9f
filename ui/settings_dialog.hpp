// The settings dialog (issue 6, "Tuning"): one row per entry of the parameter
// table (nav/param_table.hpp), on the table's pages, each with its unit, its
// default and a one-line explanation. A value outside the table's range is not
// applied: a sentence under the tabs names the key, the value and the range
// (rangeError()), the editor shows the value that stays. Reset to defaults;
// load and save the JSON profiles `footnav-cli --config` reads
// (nav/config_json.hpp); the language of the window. Apply and OK emit
// `applied`; the window re-runs the walk with it.
#pragma once

#include "nav/config.hpp"
#include "nav/param_table.hpp"

#include <QDialog>
#include <QString>
#include <QStringList>

#include <vector>

class QComboBox;
class QLabel;
class QTabWidget;
class QWidget;

namespace footnav::ui {

class SettingsTab;

class SettingsDialog : public QDialog {
  Q_OBJECT

 public:
  explicit SettingsDialog(const PipelineConfig& cfg = {}, QWidget* parent = nullptr);

  /// The parameters as the fields show them now.
  [[nodiscard]] PipelineConfig config() const;
  void setConfig(const PipelineConfig& cfg);
  /// Every field back to nav/config.hpp's defaults (the language is kept).
  void resetToDefaults();

  /// Loads a profile into the fields. On error (an unknown key, a value
  /// outside its range) the fields are unchanged and `error` holds a sentence
  /// naming the file, the key and, for a range, the value and the range.
  bool loadProfile(const QString& path, QString* error);
  /// Saves the fields as a profile (`footnav-config/1`).
  bool saveProfile(const QString& path, QString* error) const;

  /// "" (follow the system), "en" or "zh_CN".
  [[nodiscard]] QString language() const;
  void setLanguage(const QString& code);

  /// The sentence shown for the last refused value ("" when none is shown).
  [[nodiscard]] QString rangeError() const;

  /// The JSON key of every field, in the table's order ("gravity", "kf.noise.accNoise"...).
  [[nodiscard]] QStringList keys() const;
  /// The editor of a key (QDoubleSpinBox, QSpinBox, QCheckBox or QComboBox); its
  /// objectName is the key.
  [[nodiscard]] QWidget* editor(const QString& key) const;

 signals:
  /// Apply or OK: the parameters to re-run the walk with.
  void applied(const footnav::PipelineConfig& cfg);
  /// Apply or OK when the language choice changed.
  void languageChanged(const QString& code);

 private:
  friend class SettingsTab;
  struct Field {
    QString key;
    QWidget* editor = nullptr;
    const Param* param = nullptr;
    ParamValue value;  ///< the accepted value (always inside the range once edited)
  };

  void buildTabs();
  /// Writes f.value into its editor without signalling an edit.
  void showField(const Field& f);
  /// An editor's new value: taken when the table allows it, else refused
  /// with the sentence and the editor put back.
  void edited(const QString& key, const ParamValue& value);
  [[nodiscard]] static QString rangeSentence(const Param& p, const ParamValue& typed,
                                             const ParamValue& kept);
  void showRangeError(const QString& sentence, const QString& key = QString());
  void apply();
  void onLoad();
  void onSave();

  std::vector<Field> m_fields;
  QTabWidget* m_tabs = nullptr;
  QComboBox* m_language = nullptr;
  QLabel* m_rangeError = nullptr;
  QString m_rangeErrorKey;
  int m_refusals = 0;  ///< values refused so far (an editor keeps Enter after one)
  QString m_appliedLanguage;
};

}  // namespace footnav::ui
