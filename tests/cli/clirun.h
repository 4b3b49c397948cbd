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

inline CliRun runCli(const QStringList& args,
                     const QProcessEnvironment& environment = QProcessEnvironment::systemEnvironment())
{
    QProcess process;
    process.setProcessEnvironment(environment);
    process.start(kinema::test::cliExecutable(), args);
    process.waitForFinished(300000);
    CliRun run;
    run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    run.out = process.readAllStandardOutput();
    run.err = process.readAllStandardError();
    return run;
}

}  // namespace kinema::test
