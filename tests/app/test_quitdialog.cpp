// The question a user meets on quitting with unsaved edits, in German and
// Japanese: Kinema's text from its catalogue and the buttons (Save, Discard,
// Cancel) from Qt's own, both in the chosen language. Cancel keeps the session.

#include "apptestsupport.h"

#include "gltestsupport.h"

#include <translations.h>

#include <QJsonArray>
#include <QJsonObject>
#include <QLibraryInfo>

using namespace kinema;
using namespace kinema::test;

namespace {

// What the dialog showed when it was answered.
struct Shown {
    QString text;
    QString save, discard, cancel;
    QString screenshot;
};

// Reads the message box, takes its picture (when named), then presses Cancel.
std::function<void(QWidget*)> readThenCancel(Shown* shown, const QString& screenshotName)
{
    return [shown, screenshotName](QWidget* w) {
        auto* box = qobject_cast<QMessageBox*>(w);
        QVERIFY(box);
        shown->text = box->text() + QLatin1Char('\n') + box->informativeText();
        // Accelerators are the platform's business; the words are the test's.
        const auto label = [box](QMessageBox::StandardButton which) {
            QAbstractButton* button = box->button(which);
            return button ? button->text().remove(QLatin1Char('&')) : QString();
        };
        shown->save = label(QMessageBox::Save);
        shown->discard = label(QMessageBox::Discard);
        shown->cancel = label(QMessageBox::Cancel);
        if (!screenshotName.isEmpty() && QTest::qWaitForWindowExposed(box)) {
            settle(300);
            shown->screenshot = saveScreenshot(box, screenshotName);
        }
        QAbstractButton* cancel = box->button(QMessageBox::Cancel);
        QVERIFY(cancel);
        cancel->click();
    };
}

}  // namespace

class TestQuitDialog : public QObject {
    Q_OBJECT

private slots:
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void initTestCase() { setApplicationIdentity(); }
    void quitAsksInTheChosenLanguage_data();
    void quitAsksInTheChosenLanguage();
};

void TestQuitDialog::quitAsksInTheChosenLanguage_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("question");
    QTest::addColumn<QString>("save");
    QTest::addColumn<QString>("discard");
    QTest::addColumn<QString>("cancel");
    // The button words are qtbase_de.qm's and qtbase_ja.qm's (Debian's
    // qt6-translations-l10n), context QPlatformTheme.
    QTest::newRow("de") << QStringLiteral("de") << QStringLiteral("enthält nicht gespeicherte Änderungen")
                        << QStringLiteral("Speichern") << QStringLiteral("Verwerfen") << QStringLiteral("Abbrechen");
    QTest::newRow("ja") << QStringLiteral("ja") << QStringLiteral("保存されていない変更があります")
                        << QStringLiteral("保存") << QStringLiteral("変更を破棄") << QStringLiteral("キャンセル");
}

void TestQuitDialog::quitAsksInTheChosenLanguage()
{
    QFETCH(QString, language);
    QFETCH(QString, question);
    QFETCH(QString, save);
    QFETCH(QString, discard);
    QFETCH(QString, cancel);
    const QString qtCatalogue =
        QLibraryInfo::path(QLibraryInfo::TranslationsPath) + QStringLiteral("/qtbase_") + language + QStringLiteral(".qm");
    QVERIFY2(QFileInfo::exists(qtCatalogue),
             qPrintable(qtCatalogue + QStringLiteral(" is missing: install qt6-translations-l10n (tools/dev deps)")));

    // As main() does for --lang: the translators first, then the session.
    Translations translations(language);
    QVERIFY(translations.loaded());
    auto app = startApplication(QSize(1280, 800));
    QVERIFY(app);
    MainWindow* window = app->windows().front();

    // One edit through the technique, as a ring drag commits it.
    Document& document = app->document();
    const Clip* clip = document.clip(document.firstClip());
    QVERIFY(clip && clip->keyPoses.frames.size() > 2);
    const QJsonObject operation{{QStringLiteral("technique"), QStringLiteral("pose-propagation")},
                                {QStringLiteral("keyFrame"), clip->keyPoses.frames[clip->keyPoses.frames.size() / 2]},
                                {QStringLiteral("joint"), QStringLiteral("LeftArm")},
                                {QStringLiteral("rotation"), QJsonArray{0.0, 15.0, 0.0}}};
    const RunResult result = app->registry().runOperation(document, document.firstClip(), operation);
    QVERIFY2(result.ok, qPrintable(result.message));
    QVERIFY(document.isModified());

    // File ▸ Quit.
    Shown quitting;
    {
        ModalAnswer answer(QStringLiteral("saveChangesMessage"),
                           readThenCancel(&quitting, QStringLiteral("quitdialog_") + language));
        window->findChild<QAction*>(QStringLiteral("actionQuit"))->trigger();
        QVERIFY(answer.answered());
    }
    QVERIFY2(quitting.text.contains(question), qPrintable(quitting.text));
    // The informative line is Kinema's too: no English left in the dialog.
    QVERIFY2(!quitting.text.contains(QLatin1String("Do you want")), qPrintable(quitting.text));
    QCOMPARE(quitting.save, save);
    QCOMPARE(quitting.discard, discard);
    QCOMPARE(quitting.cancel, cancel);
    QVERIFY2(QFileInfo::exists(quitting.screenshot), qPrintable(quitting.screenshot));

    // Cancelled: the session, its window and the edit are all still there.
    settle();
    QCOMPARE(app->windows().size(), size_t(1));
    QVERIFY(window->isVisible());
    QVERIFY(document.isModified());

    // Closing the last window asks the same question, with the same buttons.
    Shown closing;
    {
        ModalAnswer answer(QStringLiteral("saveChangesMessage"), readThenCancel(&closing, QString()));
        QVERIFY(!window->close());
        QVERIFY(answer.answered());
    }
    QCOMPARE(closing.text, quitting.text);
    QCOMPARE(closing.save, save);
    QCOMPARE(closing.discard, discard);
    QCOMPARE(closing.cancel, cancel);
    settle();
    QVERIFY(window->isVisible());

    ModalAnswer leave(QStringLiteral("saveChangesMessage"), clickButton(QMessageBox::Discard));
    QVERIFY(app->quit(window));
    QVERIFY(leave.answered());
    QLocale::setDefault(QLocale::c());
}

QTEST_MAIN(TestQuitDialog)
#include "test_quitdialog.moc"
