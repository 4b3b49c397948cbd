// Translations: the UI follows the system locale or --lang; Qt's own strings
// follow too.

#include "apptestsupport.h"

#include <document/documentcommand.h>
#include <document/projectfile.h>
#include <testdata.h>

#include "gltestsupport.h"
#include <testpaths.h>

#include <QCborArray>
#include <QCborMap>

#include <translations.h>

#include <QDockWidget>
#include <QJsonArray>
#include <QJsonObject>
#include <QLibraryInfo>
#include <QMenuBar>
#include <QProcess>
#include <QSettings>

using namespace kinema;
using namespace kinema::test;

namespace {

QStringList menuTitles(MainWindow* window)
{
    QStringList titles;
    for (QAction* action : window->menuBar()->actions())
        titles << action->text();
    return titles;
}

}  // namespace

class TestTranslations : public QObject {
    Q_OBJECT

private slots:
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void initTestCase();
    void shipsGermanAndJapanese();
    void menusFollowTheLanguage_data();
    void menusFollowTheLanguage();
    void pluginAndViewStringsAreTranslated();
    void projectFileMessagesAreTranslated();
    void unknownLanguageStaysEnglish();
    void qtsOwnStringsAreTranslated();
    void langOptionReachesTheExecutable();
};

void TestTranslations::initTestCase()
{
    setApplicationIdentity();
    QSettings().clear();
}

void TestTranslations::shipsGermanAndJapanese()
{
    const QStringList languages = Translations::availableLanguages();
    QVERIFY2(languages.contains(QStringLiteral("de")), qPrintable(languages.join(u',')));
    QVERIFY2(languages.contains(QStringLiteral("ja")), qPrintable(languages.join(u',')));
}

void TestTranslations::menusFollowTheLanguage_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QStringList>("menus");
    QTest::addColumn<QString>("save");
    QTest::addColumn<QString>("newWindow");
    QTest::newRow("de") << QStringLiteral("de")
                        << QStringList{"&Datei", "&Bearbeiten", "&Posenbaum", "&Ansicht", "&Fenster", "&Hilfe"}
                        << QStringLiteral("&Speichern") << QStringLiteral("&Neues Fenster");
    QTest::newRow("de_AT falls back to de")
        << QStringLiteral("de_AT")
        << QStringList{"&Datei", "&Bearbeiten", "&Posenbaum", "&Ansicht", "&Fenster", "&Hilfe"}
        << QStringLiteral("&Speichern") << QStringLiteral("&Neues Fenster");
    QTest::newRow("ja") << QStringLiteral("ja") << QStringList{"ファイル(&F)", "編集(&E)",       "ポーズツリー(&T)",
                                                               "表示(&V)",     "ウィンドウ(&W)", "ヘルプ(&H)"}
                        << QStringLiteral("保存(&S)") << QStringLiteral("新しいウィンドウ(&N)");
}

void TestTranslations::menusFollowTheLanguage()
{
    QFETCH(QString, language);
    QFETCH(QStringList, menus);
    QFETCH(QString, save);
    QFETCH(QString, newWindow);
    Translations translations(language);
    QVERIFY(translations.loaded());
    QCOMPARE(QLocale().name().left(2), language.left(2));

    Application app;
    app.loadPlugins();
    QVERIFY(app.start());
    MainWindow* window = app.windows().front();
    QVERIFY(QTest::qWaitForWindowExposed(window));
    QCOMPARE(menuTitles(window), menus);
    QCOMPARE(window->findChild<QAction*>(QStringLiteral("actionSave"))->text(), save);
    QCOMPARE(window->findChild<QAction*>(QStringLiteral("actionNewWindow"))->text(), newWindow);
    QVERIFY(window->findChild<QDockWidget*>(QStringLiteral("undoHistoryDock"))->windowTitle() !=
            QLatin1String("Undo History"));
    settle(800);
    saveScreenshot(window, QStringLiteral("mainwindow_") + language);
    app.quit(window);
    QLocale::setDefault(QLocale::c());
}

void TestTranslations::pluginAndViewStringsAreTranslated()
{
    // One catalogue serves the shell, the views and the plugins: the plugin's
    // command text and the timeline's buttons come out German too.
    Translations translations(QStringLiteral("de"));
    Application app;
    app.loadPlugins();
    QVERIFY(app.start());
    MainWindow* window = app.windows().front();
    Document& document = app.document();
    const Clip* clip = document.clip(document.firstClip());
    const QJsonObject operation{{QStringLiteral("technique"), QStringLiteral("pose-propagation")},
                                {QStringLiteral("keyFrame"), clip->keyPoses.frames[clip->keyPoses.frames.size() / 2]},
                                {QStringLiteral("joint"), QStringLiteral("RightArm")},
                                {QStringLiteral("rotation"), QJsonArray{0.0, 0.0, 12.0}}};
    const RunResult result = app.registry().runOperation(document, document.firstClip(), operation);
    QVERIFY2(result.ok, qPrintable(result.message));
    const QString undo = window->findChild<QAction*>(QStringLiteral("actionUndo"))->text();
    QVERIFY2(undo.startsWith(QStringLiteral("&Rückgängig: ")) && undo.contains(QStringLiteral("Schlüsselpose")),
             qPrintable(undo));
    QStringList buttons;
    for (QAbstractButton* button : window->findChildren<QAbstractButton*>())
        buttons << button->text();
    QVERIFY2(buttons.contains(QStringLiteral("Alles einpassen")), qPrintable(buttons.join(u'|')));
    // A refused operation's message is German as well.
    const RunResult refused = app.registry().runOperation(document, document.firstClip(),
                                                          {{QStringLiteral("technique"), QStringLiteral("nope")}});
    QVERIFY(!refused.ok);
    QVERIFY2(refused.message.contains(QStringLiteral("unbekannte Technik")), qPrintable(refused.message));
    ModalAnswer discard(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    app.quit(window);
    QLocale::setDefault(QLocale::c());
}

void TestTranslations::projectFileMessagesAreTranslated()
{
    // The reader's messages come from helpers outside ProjectFile; they must
    // still be found under its context. A project whose first joint's offset
    // has two numbers:
    Document document;
    Clip clip = prepareClip(loadClip("jump_cmu_01_01.bvh").slice(0, 2), QStringLiteral("jump"), {});
    document.undoStack().push(new AddClipCommand(document, clip));
    QCborMap map = ProjectFile::toCbor(document);
    QCborArray clips = map.value(QStringLiteral("clips")).toArray();
    QCborMap first = clips.at(0).toMap();
    QCborMap skeleton = first.value(QStringLiteral("skeleton")).toMap();
    QCborArray joints = skeleton.value(QStringLiteral("joints")).toArray();
    QCborMap joint = joints.at(0).toMap();
    joint.insert(QStringLiteral("offset"), QCborArray{1.0, 2.0});
    joints[0] = joint;
    skeleton.insert(QStringLiteral("joints"), joints);
    first.insert(QStringLiteral("skeleton"), skeleton);
    clips[0] = first;
    map.insert(QStringLiteral("clips"), clips);
    const QByteArray data = QCborValue(map).toCbor();
    for (const auto& [language, words] : {std::pair{QStringLiteral("de"), QStringLiteral("drei Zahlen erwartet")},
                                          std::pair{QStringLiteral("ja"), QStringLiteral("3 つの数値が必要です")}}) {
        Translations translations(language);
        QString error;
        std::vector<Clip> read;
        QVERIFY(!ProjectFile::decode(data, QStringLiteral("broken.kinema"), &read, nullptr, &error));
        QVERIFY2(error.contains(words), qPrintable(error));
        QVERIFY2(error.contains(QStringLiteral("broken.kinema")), qPrintable(error));
    }
    QLocale::setDefault(QLocale::c());
}

void TestTranslations::unknownLanguageStaysEnglish()
{
    Translations translations(QStringLiteral("xx"));
    QVERIFY(!translations.loaded());
    Application app;
    app.loadPlugins();
    QVERIFY(app.start());
    QCOMPARE(menuTitles(app.windows().front()),
             (QStringList{"&File", "&Edit", "Pose &Tree", "&View", "&Window", "&Help"}));
    app.quit(app.windows().front());
    QLocale::setDefault(QLocale::c());
}

void TestTranslations::qtsOwnStringsAreTranslated()
{
    // tools/dev installs Qt's catalogues (qt6-translations-l10n): without
    // them Qt's buttons stay English, so their absence fails, not skips.
    const QString catalogue = QLibraryInfo::path(QLibraryInfo::TranslationsPath) + QStringLiteral("/qtbase_de.qm");
    QVERIFY2(QFileInfo::exists(catalogue), qPrintable(catalogue + QStringLiteral(" is missing")));
    Translations translations(QStringLiteral("de"));
    QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"), QStringLiteral("Abbrechen"));
    QLocale::setDefault(QLocale::c());
}

void TestTranslations::langOptionReachesTheExecutable()
{
    // main() reads --lang before anything prints: the help text is German.
    QProcess kinema;
    kinema.start(kinemaExecutable(), {QStringLiteral("--lang"), QStringLiteral("de"), QStringLiteral("--help")});
    QVERIFY(kinema.waitForFinished(60000));
    QCOMPARE(kinema.exitCode(), 0);
    const QString help = QString::fromUtf8(kinema.readAllStandardOutput());
    QVERIFY2(help.contains(QStringLiteral("Sprache")), qPrintable(help));

    kinema.start(kinemaExecutable(), {QStringLiteral("--lang"), QStringLiteral("ja"), QStringLiteral("--help")});
    QVERIFY(kinema.waitForFinished(60000));
    QVERIFY2(QString::fromUtf8(kinema.readAllStandardOutput()).contains(QStringLiteral("言語")), "no Japanese help");

    // A bad argument is a usage error, in the chosen language too.
    kinema.start(kinemaExecutable(), {QStringLiteral("a.bvh"), QStringLiteral("b.bvh")});
    QVERIFY(kinema.waitForFinished(60000));
    QCOMPARE(kinema.exitCode(), 64);
}

QTEST_MAIN(TestTranslations)
#include "test_translations.moc"
