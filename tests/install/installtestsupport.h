#pragma once

// Running the installed programs and the desktop's own validators from the
// install tests.

#include <QByteArray>
#include <QFile>
#include <QHash>
#include <QProcess>
#include <QStandardPaths>
#include <QString>
#include <QStringList>

namespace kinema::test {

struct Run {
    QString command;
    bool started = false;
    bool finished = false;
    QProcess::ExitStatus status = QProcess::NormalExit;
    int exitCode = -1;
    QByteArray out;
    QByteArray err;

    bool succeeded() const { return started && finished && status == QProcess::NormalExit && exitCode == 0; }
    QString describe() const
    {
        QString state = !started    ? QStringLiteral("did not start")
                        : !finished ? QStringLiteral("timed out")
                        : status == QProcess::CrashExit ? QStringLiteral("crashed")
                                                        : QStringLiteral("exit code %1").arg(exitCode);
        return command + QStringLiteral(": ") + state + QStringLiteral("\n--- stdout\n") + QString::fromLocal8Bit(out) +
               QStringLiteral("--- stderr\n") + QString::fromLocal8Bit(err);
    }
};

inline Run run(const QString& program, const QStringList& arguments, const QString& workingDirectory,
               const QProcessEnvironment& environment = QProcessEnvironment::systemEnvironment(),
               int timeoutMs = 120000)
{
    Run result;
    result.command = program + QLatin1Char(' ') + arguments.join(QLatin1Char(' '));
    QProcess process;
    process.setProgram(program);
    process.setArguments(arguments);
    process.setWorkingDirectory(workingDirectory);
    process.setProcessEnvironment(environment);
    process.start();
    result.started = process.waitForStarted();
    if (!result.started) {
        result.err = process.errorString().toLocal8Bit();
        return result;
    }
    result.finished = process.waitForFinished(timeoutMs);
    if (!result.finished) {
        process.kill();
        process.waitForFinished();
    }
    result.status = process.exitStatus();
    result.exitCode = process.exitCode();
    result.out = process.readAllStandardOutput();
    result.err = process.readAllStandardError();
    return result;
}

// A tool tools/dev installs; missing, it fails with the package to install
// rather than skipping, since CI must run every check.
inline Run runTool(const QString& tool, const QStringList& arguments, const QString& workingDirectory,
                   const QProcessEnvironment& environment = QProcessEnvironment::systemEnvironment())
{
    static const QHash<QString, QString> packages = {
        {QStringLiteral("desktop-file-validate"), QStringLiteral("desktop-file-utils")},
        {QStringLiteral("appstreamcli"), QStringLiteral("appstream")},
        {QStringLiteral("update-mime-database"), QStringLiteral("shared-mime-info")},
        {QStringLiteral("xdotool"), QStringLiteral("xdotool")},
        {QStringLiteral("dpkg-deb"), QStringLiteral("dpkg")},
        {QStringLiteral("dpkg-shlibdeps"), QStringLiteral("dpkg-dev")},
    };
    const QString path = QStandardPaths::findExecutable(tool);
    if (path.isEmpty()) {
        Run missing;
        missing.command = tool;
        missing.err = QStringLiteral("%1 is not installed: tools/dev deps installs it (Debian package %2)")
                          .arg(tool, packages.value(tool, tool))
                          .toLocal8Bit();
        return missing;
    }
    return run(path, arguments, workingDirectory, environment);
}

// The frame count a BVH file's header declares ("Frames: N"), read here
// independently of Kinema's reader; -1 when there is none.
inline int declaredFrames(const QString& bvhPath)
{
    QFile file(bvhPath);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        return -1;
    while (!file.atEnd()) {
        const QByteArray line = file.readLine().trimmed();
        if (line.startsWith("Frames:"))
            return line.mid(7).trimmed().toInt();
    }
    return -1;
}

// One key of a .desktop file's [Desktop Entry] group, untranslated; empty
// when absent. (QSettings would take the ';' of list values for comments.)
inline QString desktopEntryValue(const QString& desktopFile, const char* key)
{
    QFile file(desktopFile);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        return {};
    bool inEntry = false;
    const QByteArray prefix = QByteArray(key) + '=';
    while (!file.atEnd()) {
        const QByteArray line = file.readLine().trimmed();
        if (line.startsWith('['))
            inEntry = line == "[Desktop Entry]";
        else if (inEntry && line.startsWith(prefix))
            return QString::fromUtf8(line.mid(prefix.size()));
    }
    return {};
}

}  // namespace kinema::test
