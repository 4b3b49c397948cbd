#pragma once

// Runs the real kinema-cli (kinema::test::cliExecutable(), testpaths.h) as a
// user does, and keeps what it said and how it ended.

#include <testpaths.h>

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStringList>

namespace kinema::test {

struct CliRun {
    int exitCode = -1;  // -1 when the process crashed or did not finish
    QByteArray out;
    QByteArray err;
    QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
};

// A run still going after `timeoutMs` is killed and counts as not finished,
// so a command that hangs fails its test instead of holding it up.
inline CliRun runCli(const QStringList& args,
                     const QProcessEnvironment& environment = QProcessEnvironment::systemEnvironment(),
                     int timeoutMs = 300000)
{
    QProcess process;
    process.setProcessEnvironment(environment);
    process.start(kinema::test::cliExecutable(), args);
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        process.waitForFinished();
        return CliRun{};
    }
    CliRun run;
    run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    run.out = process.readAllStandardOutput();
    run.err = process.readAllStandardError();
    return run;
}

}  // namespace kinema::test
