// The .deb CPack makes of this build (tools/dev package makes the same from
// the release build): its control fields declare what it needs from Debian,
// and it carries the programs and desktop files but no test or bench.

#include "installtestsupport.h"

#include <testpaths.h>

#include <QDir>
#include <QElapsedTimer>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

namespace kinema {

class TestDebPackage : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void controlFields();
    void dependsOnQtOsgAndAssimp();
    void contents();

private:
    QString field(const char* name) const;

    QTemporaryDir m_dir;
    QString m_deb;
    QString m_control;
    QStringList m_files;
};

void TestDebPackage::initTestCase()
{
    QVERIFY(m_dir.isValid());
    QElapsedTimer timer;
    timer.start();
    const test::Run cpack = test::run(
        QStringLiteral(KINEMA_CPACK),
        {QStringLiteral("--config"), kinema::test::binaryFile("CPackConfig.cmake"), QStringLiteral("-B"), m_dir.path()},
        kinema::test::binaryDir(), QProcessEnvironment::systemEnvironment(), 300000);
    QVERIFY2(cpack.succeeded(), qPrintable(cpack.describe()));
    qInfo("cpack took %lld ms", qlonglong(timer.elapsed()));
    const QStringList debs = QDir(m_dir.path()).entryList({QStringLiteral("*.deb")}, QDir::Files);
    QCOMPARE(debs.size(), 1);
    m_deb = QDir(m_dir.path()).filePath(debs.first());

    const test::Run info = test::runTool(QStringLiteral("dpkg-deb"), {QStringLiteral("--field"), m_deb}, m_dir.path());
    QVERIFY2(info.succeeded(), qPrintable(info.describe()));
    m_control = QString::fromUtf8(info.out);
    const test::Run list =
        test::runTool(QStringLiteral("dpkg-deb"), {QStringLiteral("--contents"), m_deb}, m_dir.path());
    QVERIFY2(list.succeeded(), qPrintable(list.describe()));
    // "-rwxr-xr-x root/root 12345 2026-01-01 00:00 ./usr/bin/kinema"
    for (const QString& line : QString::fromUtf8(list.out).split(QLatin1Char('\n'), Qt::SkipEmptyParts))
        m_files << line.section(QLatin1String(" ./"), 1).section(QLatin1String(" -> "), 0, 0);
    qInfo("%s: %lld bytes, %lld entries", qPrintable(debs.first()), qlonglong(QFileInfo(m_deb).size()),
          qlonglong(m_files.size()));
}

QString TestDebPackage::field(const char* name) const
{
    const QRegularExpression re(QStringLiteral("^%1: (.*)$").arg(QLatin1String(name)),
                                QRegularExpression::MultilineOption);
    return re.match(m_control).captured(1).trimmed();
}

void TestDebPackage::controlFields()
{
    QCOMPARE(field("Package"), QStringLiteral("kinema"));
    QCOMPARE(field("Version"), QStringLiteral(KINEMA_VERSION));
    QVERIFY2(!field("Architecture").isEmpty() && field("Architecture") != QLatin1String("all"), qPrintable(m_control));
    QVERIFY2(!field("Maintainer").isEmpty(), qPrintable(m_control));
    QCOMPARE(field("Section"), QStringLiteral("graphics"));
    QVERIFY2(field("Recommends").contains(QLatin1String("qt6-translations-l10n")), qPrintable(m_control));
}

void TestDebPackage::dependsOnQtOsgAndAssimp()
{
    // dpkg-shlibdeps read these off the binaries; none is written by hand.
    const QStringList depends = field("Depends").split(QStringLiteral(", "), Qt::SkipEmptyParts);
    QVERIFY2(!depends.isEmpty(), qPrintable(m_control));
    for (const char* package : {"libqt6core6", "libqt6gui6", "libqt6widgets6", "libqt6openglwidgets6",
                                "libopenscenegraph161", "libassimp5", "libc6", "libstdc++6"}) {
        bool found = false;
        for (const QString& entry : depends)
            found = found || entry.section(QLatin1Char(' '), 0, 0) == QLatin1String(package);
        QVERIFY2(found,
                 qPrintable(QStringLiteral("Depends lacks %1: %2").arg(QLatin1String(package), field("Depends"))));
    }
}

void TestDebPackage::contents()
{
    const QString lib = QStringLiteral("usr/" KINEMA_INSTALL_LIBDIR "/");
    for (const QString& file : {QStringLiteral("usr/bin/kinema"), QStringLiteral("usr/bin/kinema-cli"),
                                lib + QStringLiteral("kinema/plugins/libkinema_posepropagation.so"),
                                lib + QStringLiteral("cmake/Kinema/KinemaConfig.cmake"),
                                QStringLiteral("usr/share/applications/org.kinema.Kinema.desktop"),
                                QStringLiteral("usr/share/metainfo/org.kinema.Kinema.metainfo.xml"),
                                QStringLiteral("usr/share/mime/packages/org.kinema.Kinema.xml"),
                                QStringLiteral("usr/share/icons/hicolor/scalable/apps/org.kinema.Kinema.svg"),
                                QStringLiteral("usr/share/icons/hicolor/256x256/apps/org.kinema.Kinema.png")})
        QVERIFY2(m_files.contains(file), qPrintable(file + QStringLiteral(" is not in the package")));
    static const QRegularExpression testLike(QStringLiteral("(^|/)(test|bench|fuzz)|testplugin"));
    for (const QString& file : m_files)
        QVERIFY2(file.startsWith(QLatin1String("usr/include/")) || !testLike.match(file).hasMatch(), qPrintable(file));
}

}  // namespace kinema

QTEST_GUILESS_MAIN(kinema::TestDebPackage)
#include "test_debpackage.moc"
