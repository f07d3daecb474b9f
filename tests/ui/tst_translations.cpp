// The window's languages (issue 6, "Languages"; docs/translations.md):
// the zh_CN translator loads from the resources and reaches real widgets;
// every message of both .ts files is finished with the placeholders of its
// source; every single-literal tr() of ui/ and app/ (not app/cli/) is in the
// .ts, so a stale .ts fails; an unknown language fails without a crash.
#include "ui/banner.hpp"
#include "ui/i18n.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QStandardPaths>
#include <QXmlStreamReader>
#include <QtTest>

#include <map>

using namespace footnav;

namespace {

const QString kRoot = QDir::cleanPath(QStringLiteral(FOOTNAV_TEST_DATA "/../.."));

struct Message {
  QString context;
  QString source;
  QStringList translations;  // one, or the numerus forms
  QString type;              // "", "unfinished", "vanished", "obsolete"
  bool numerus = false;
  QString comment;  // the disambiguation of tr(source, comment)
};

// Reads a Qt Linguist .ts file (TS 2.1: context > name, message > source, translation).
QList<Message> readTs(const QString& path, QString* error) {
  QList<Message> out;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) {
    *error = QStringLiteral("%1: %2").arg(path, f.errorString());
    return out;
  }
  QXmlStreamReader xml(&f);
  QString context;
  Message m;
  while (!xml.atEnd()) {
    xml.readNext();
    if (!xml.isStartElement()) continue;
    const auto name = xml.name();
    if (name == u"name") {
      context = xml.readElementText();
    } else if (name == u"message") {
      m = Message{};
      m.context = context;
      m.numerus = xml.attributes().value(QLatin1String("numerus")) == u"yes";
    } else if (name == u"source") {
      m.source = xml.readElementText();
    } else if (name == u"comment") {
      m.comment = xml.readElementText();
    } else if (name == u"translation") {
      m.type = xml.attributes().value(QLatin1String("type")).toString();
      if (m.numerus) {
        while (xml.readNextStartElement()) m.translations << xml.readElementText();
      } else {
        m.translations << xml.readElementText();
      }
      out << m;
    }
  }
  if (xml.hasError()) {
    *error = QStringLiteral("%1:%2: %3").arg(path).arg(xml.lineNumber()).arg(xml.errorString());
  }
  return out;
}

QString tsPath(const QString& language) {
  return kRoot + QStringLiteral("/translations/footnav_") + language + QStringLiteral(".ts");
}

// %1..%9 and %n, sorted, so reordering in a translation is allowed.
QStringList placeholders(const QString& s) {
  static const QRegularExpression re(QStringLiteral("%L?([1-9]|n)"));
  QStringList out;
  for (const auto& m : re.globalMatch(s)) out << m.captured(1);
  out.sort();
  return out;
}

QString unescapeCpp(QString s) {
  static const std::map<QChar, QChar> kEscapes = {
      {u'n', u'\n'}, {u't', u'\t'}, {u'"', u'"'}, {u'\'', u'\''}, {u'\\', u'\\'}};
  QString out;
  for (qsizetype i = 0; i < s.size(); ++i) {
    if (s[i] == u'\\' && i + 1 < s.size() && kEscapes.count(s[i + 1]) != 0) {
      out += kEscapes.at(s[++i]);
    } else {
      out += s[i];
    }
  }
  return out;
}

// Every tr("...") / translate("ctx", "...") whose text is one literal, in the
// folders translations/CMakeLists.txt gives lupdate, and nav/param_table.cpp.
QStringList sourceStrings(QStringList* files) {
  static const QRegularExpression re(QStringLiteral(
      R"re((?:\btr|\btranslate\(\s*"[^"]*"\s*,)\s*\(?\s*"((?:[^"\\\n]|\\.)*)"\s*[,)])re"));
  QStringList out;
  const auto scan = [&](const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return;
    *files << f.fileName();
    const QString text = QString::fromUtf8(f.readAll());
    for (const auto& m : re.globalMatch(text)) out << unescapeCpp(m.captured(1));
  };
  for (const QString& dir : {QStringLiteral("ui"), QStringLiteral("app"),
                             QStringLiteral("app/link"), QStringLiteral("app/export")}) {
    QDirIterator it(kRoot + u'/' + dir, {QStringLiteral("*.cpp"), QStringLiteral("*.hpp")},
                    QDir::Files);
    while (it.hasNext()) scan(it.next());
  }
  // The parameter table's texts (nav/ has no Qt; its tr() is the English text).
  scan(kRoot + QStringLiteral("/nav/param_table.cpp"));
  return out;
}

}  // namespace

class TestTranslations : public QObject {
  Q_OBJECT

 private slots:
  // The saved-language check writes QSettings: keep it out of the user's file.
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
  void cleanup() { ui::installTranslations(*QCoreApplication::instance(), QStringLiteral("en")); }

  void shipsEnglishAndChinese() {
    QCOMPARE(ui::availableLanguages(), (QStringList{"en", "zh_CN"}));
    for (const QString& code : ui::availableLanguages()) {
      QVERIFY2(QFile::exists(QStringLiteral(":/footnav/i18n/footnav_%1.qm").arg(code)),
               qPrintable(code));
    }
  }

  void chineseLoadsFromResources() {
    QString error;
    const QList<Message> ts = readTs(tsPath(QStringLiteral("zh_CN")), &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY(ui::installTranslations(*QCoreApplication::instance(), QStringLiteral("zh_CN")));
    QCOMPARE(ui::installedLanguage(), QStringLiteral("zh_CN"));
    // Every non-numerus message of the .ts comes back from the compiled .qm
    // under its context, so a stale or empty .qm fails here.
    int checked = 0;
    for (const Message& m : ts) {
      if (m.numerus) continue;
      const QByteArray comment = m.comment.toUtf8();
      const QString got =
          QCoreApplication::translate(qPrintable(m.context), qPrintable(m.source),
                                      m.comment.isEmpty() ? nullptr : comment.constData());
      QVERIFY2(got == m.translations.value(0),
               qPrintable(QStringLiteral("[%1] \"%2\" -> \"%3\"").arg(m.context, m.source, got)));
      ++checked;
    }
    QVERIFY(checked > 100);
    // The namespaced contexts lupdate wrote match the metaObject of a real widget.
    ui::Banner banner;
    QStringList buttons;
    for (const QPushButton* b : banner.findChildren<QPushButton*>()) buttons << b->text();
    QVERIFY2(buttons.contains(QStringLiteral("重新连接")), qPrintable(buttons.join(u',')));
    QCOMPARE(QCoreApplication::translate("footnav::ui::MainWindow", "&File"),
             QStringLiteral("文件(&F)"));
  }

  void numerusFormsLoad() {
    QVERIFY(ui::installTranslations(*QCoreApplication::instance(), QStringLiteral("en")));
    QCOMPARE(QCoreApplication::translate(
                 "ExportText", "Wrote %n track file(s) in local metres to %1.", nullptr, 1)
                 .arg(QStringLiteral("d")),
             QStringLiteral("Wrote 1 track file in local metres to d."));
    QCOMPARE(QCoreApplication::translate(
                 "ExportText", "Wrote %n track file(s) in local metres to %1.", nullptr, 3)
                 .arg(QStringLiteral("d")),
             QStringLiteral("Wrote 3 track files in local metres to d."));
    QVERIFY(ui::installTranslations(*QCoreApplication::instance(), QStringLiteral("zh_CN")));
    QCOMPARE(QCoreApplication::translate(
                 "ExportText", "Wrote %n track file(s) in local metres to %1.", nullptr, 3)
                 .arg(QStringLiteral("d")),
             QStringLiteral("已将 3 个本地米制坐标的轨迹文件写入 d。"));
  }

  void switchingBackAndUnknownLanguage() {
    QVERIFY(ui::installTranslations(*QCoreApplication::instance(), QStringLiteral("zh_CN")));
    QVERIFY(ui::installTranslations(*QCoreApplication::instance(), QStringLiteral("en")));
    QCOMPARE(QCoreApplication::translate("footnav::ui::MainWindow", "&File"),
             QStringLiteral("&File"));
    QVERIFY(ui::installTranslations(*QCoreApplication::instance(), QStringLiteral("zh_CN")));
    QTest::ignoreMessage(QtWarningMsg, QRegularExpression(QStringLiteral("no translation.*'xx'")));
    QVERIFY(!ui::installTranslations(*QCoreApplication::instance(), QStringLiteral("xx")));
    QCOMPARE(ui::installedLanguage(), QString());
    // The Chinese translator is gone, not left behind.
    QCOMPARE(QCoreApplication::translate("footnav::ui::MainWindow", "&File"),
             QStringLiteral("&File"));
  }

  void followsTheSystemLocale() {
    QCOMPARE(ui::resolveLanguage({}, QLocale(QStringLiteral("zh_CN"))), QStringLiteral("zh_CN"));
    QCOMPARE(ui::resolveLanguage(
                 {}, QLocale(QLocale::Chinese, QLocale::SimplifiedHanScript, QLocale::Singapore)),
             QStringLiteral("zh_CN"));
    QCOMPARE(ui::resolveLanguage({}, QLocale(QStringLiteral("zh_TW"))), QStringLiteral("en"));
    QCOMPARE(ui::resolveLanguage({}, QLocale(QStringLiteral("en_GB"))), QStringLiteral("en"));
    QCOMPARE(ui::resolveLanguage({}, QLocale(QStringLiteral("de_DE"))), QStringLiteral("en"));
    QCOMPARE(ui::resolveLanguage({}, QLocale::c()), QStringLiteral("en"));
    QCOMPARE(ui::resolveLanguage(QStringLiteral("zh-CN")), QStringLiteral("zh_CN"));
    QCOMPARE(ui::resolveLanguage(QStringLiteral("en"), QLocale(QStringLiteral("zh_CN"))),
             QStringLiteral("en"));
  }

  void savedChoiceRoundTrips() {
    const QString before = ui::savedLanguage();
    ui::saveLanguage(QStringLiteral("zh_CN"));
    QCOMPARE(ui::savedLanguage(), QStringLiteral("zh_CN"));
    ui::saveLanguage(before);
    QCOMPARE(ui::savedLanguage(), before);
  }

  void everyMessageIsTranslated_data() {
    QTest::addColumn<QString>("language");
    for (const QString& code : ui::availableLanguages()) QTest::newRow(qPrintable(code)) << code;
  }

  void everyMessageIsTranslated() {
    QFETCH(QString, language);
    QString error;
    const QList<Message> ts = readTs(tsPath(language), &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY(ts.size() > 100);
    for (const Message& m : ts) {
      const QString where = QStringLiteral("%1 [%2] \"%3\"").arg(language, m.context, m.source);
      QVERIFY2(m.type.isEmpty(),
               qPrintable(QStringLiteral("untranslated (%1): %2").arg(m.type, where)));
      QVERIFY2(!m.translations.isEmpty(), qPrintable(QStringLiteral("no translation: ") + where));
      for (const QString& t : m.translations) {
        QVERIFY2(!t.trimmed().isEmpty(), qPrintable(QStringLiteral("empty translation: ") + where));
        QVERIFY2(placeholders(t) == placeholders(m.source),
                 qPrintable(QStringLiteral("placeholders differ in \"%1\": ").arg(t) + where));
      }
      if (m.numerus) {
        QVERIFY2(m.translations.size() == (language == u"zh_CN" ? 1 : 2),
                 qPrintable(QStringLiteral("wrong number of plural forms: ") + where));
      }
    }
  }

  void tsCoversTheSources() {
    QString error;
    QSet<QString> sources;
    for (const Message& m : readTs(tsPath(QStringLiteral("zh_CN")), &error)) sources << m.source;
    QVERIFY2(error.isEmpty(), qPrintable(error));
    // The window's docks and menus (ui/main_window.cpp) by name...
    for (const char* s : {"Raw sensors", "Attitude", "ZUPT detector", "Floor plan",
                          "Errors and OEKF internals", "&File", "&View", "&Help"}) {
      QVERIFY2(sources.contains(QString::fromUtf8(s)), s);
    }
    // ...and every one-literal tr() of the sources lupdate scans.
    QStringList files;
    const QStringList inCode = sourceStrings(&files);
    QVERIFY(files.size() > 20);
    QVERIFY(inCode.size() > 300);
    for (const QString& s : inCode) {
      QVERIFY2(sources.contains(s),
               qPrintable(QStringLiteral("\"%1\" is in the sources but not in "
                                         "translations/footnav_zh_CN.ts: run cmake --build "
                                         "<build> --target update_translations, then translate")
                              .arg(s)));
    }
  }
};

QTEST_MAIN(TestTranslations)
#include "tst_translations.moc"
