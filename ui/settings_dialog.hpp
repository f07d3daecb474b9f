// The settings dialog (issue 6, "Tuning"): every parameter of every stage of
// PipelineConfig (nav/config.hpp), grouped in tabs, each with its unit, its
// default and a one-line explanation; reset to defaults; load and save the
// JSON profiles `footnav-cli --config` reads (nav/config_json.hpp); the
// language of the window. Apply and OK emit `applied`; the window re-runs
// the walk with it.
#pragma once

#include "nav/config.hpp"

#include <QDialog>
#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

class QComboBox;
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

  /// Loads a profile into the fields. On error the fields are unchanged and
  /// `error` holds a sentence naming the file and the offending key. A value
  /// outside an editor's range is limited to it and named in `warning`.
  bool loadProfile(const QString& path, QString* error, QString* warning = nullptr);
  /// Saves the fields as a profile (`footnav-config/1`).
  bool saveProfile(const QString& path, QString* error) const;

  /// "" (follow the system), "en" or "zh_CN".
  [[nodiscard]] QString language() const;
  void setLanguage(const QString& code);

  /// The JSON key of every field ("detector.accVarMax", "kf.noise.accNoise"...).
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
    std::function<void(const PipelineConfig&)> show;  ///< config -> editor
    std::function<void(PipelineConfig&)> take;        ///< editor -> config
  };

  void buildTabs();
  /// After setConfig(cfg): the keys whose value the editors could not hold.
  [[nodiscard]] QStringList limitedKeys(const PipelineConfig& cfg) const;
  void apply();
  void onLoad();
  void onSave();

  std::vector<Field> m_fields;
  QTabWidget* m_tabs = nullptr;
  QComboBox* m_language = nullptr;
  QString m_appliedLanguage;
};

}  // namespace footnav::ui
