// CommandLine: `kinema [--lang CODE] [FILE]`.

#include "gltestsupport.h"

#include <commandline.h>

#include <testpaths.h>

#include <QProcess>
#include <QTest>

using namespace kinema;

class TestCommandLine : public QObject {
    Q_OBJECT

private slots:
    void cleanupTestCase() { kinema::test::keepGlDriverMapped(); }
    void parses_data();
    void parses();
    void languageIsFoundBeforeParsing_data();
    void languageIsFoundBeforeParsing();
    void qtArgumentsPassThroughToQt();
};

void TestCommandLine::parses_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("file");
    QTest::addColumn<bool>("error");
    QTest::newRow("nothing: the sample") << QStringList{} << QString() << QString() << false;
    QTest::newRow("a file") << QStringList{"walk.bvh"} << QString() << "walk.bvh" << false;
    QTest::newRow("--lang de") << QStringList{"--lang", "de"} << "de" << QString() << false;
    QTest::newRow("--lang=ja and a project") << QStringList{"--lang=ja", "a.kinema"} << "ja"
                                             << "a.kinema" << false;
    QTest::newRow("file before --lang") << QStringList{"a.kinema", "--lang", "de"} << "de"
                                        << "a.kinema" << false;
    QTest::newRow("a file named like an option") << QStringList{"--", "-odd.bvh"} << QString() << "-odd.bvh" << false;
    QTest::newRow("two files") << QStringList{"a.bvh", "b.bvh"} << QString() << QString() << true;
    QTest::newRow("unknown option") << QStringList{"--frobnicate"} << QString() << QString() << true;
    QTest::newRow("--lang without a value") << QStringList{"--lang"} << QString() << QString() << true;
}

void TestCommandLine::parses()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, language);
    QFETCH(QString, file);
    QFETCH(bool, error);
    arguments.prepend(QStringLiteral("kinema"));
    const CommandLine line = CommandLine::parse(arguments);
    QCOMPARE(!line.error.isEmpty(), error);
    if (!error) {
        QCOMPARE(line.language, language);
        QCOMPARE(line.file, file);
    }
}

void TestCommandLine::languageIsFoundBeforeParsing_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("language");
    QTest::newRow("none") << QStringList{"walk.bvh"} << QString();
    QTest::newRow("--lang de") << QStringList{"--lang", "de", "walk.bvh"} << "de";
    QTest::newRow("--lang=ja") << QStringList{"--lang=ja"} << "ja";
    QTest::newRow("-lang de") << QStringList{"-lang", "de"} << "de";
    QTest::newRow("after --") << QStringList{"--", "--lang", "de"} << QString();
}

void TestCommandLine::languageIsFoundBeforeParsing()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, language);
    arguments.prepend(QStringLiteral("kinema"));
    QCOMPARE(CommandLine::languageIn(arguments), language);
}

void TestCommandLine::qtArgumentsPassThroughToQt()
{
    // QApplication takes its own options out before ours are parsed, so
    // -style does not count as an unknown option (or as the file).
    QProcess kinema;
    kinema.start(kinema::test::kinemaExecutable(),
                 {QStringLiteral("-style"), QStringLiteral("Fusion"), QStringLiteral("--version")});
    QVERIFY(kinema.waitForFinished(60000));
    QCOMPARE(kinema.exitCode(), 0);
    QVERIFY2(kinema.readAllStandardOutput().toLower().contains("kinema"), "no version printed");
}

QTEST_GUILESS_MAIN(TestCommandLine)
#include "test_commandline.moc"
