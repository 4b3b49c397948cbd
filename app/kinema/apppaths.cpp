#include "apppaths.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace kinema::apppaths {

namespace {

QString firstExisting(const QStringList& candidates)
{
    for (const QString& candidate : candidates) {
        const QFileInfo info(candidate);
        if (info.isFile())
            return info.absoluteFilePath();
    }
    return {};
}

}  // namespace

QString sampleClip()
{
    const QString exeDir = QCoreApplication::applicationDirPath();
    return firstExisting({
        exeDir + QStringLiteral("/../" KINEMA_DATA_INSTALL_DIR "/samples/walk.bvh"),
        QStringLiteral(KINEMA_SAMPLE_BUILD_DIR "/walk.bvh"),
    });
}

QString kinemaCli()
{
    const QString fromEnvironment = qEnvironmentVariable("KINEMA_CLI");
    if (!fromEnvironment.isEmpty())
        return QFileInfo(fromEnvironment).isFile() ? QFileInfo(fromEnvironment).absoluteFilePath() : QString();
    const QString exeDir = QCoreApplication::applicationDirPath();
    return firstExisting({
        exeDir + QStringLiteral("/kinema-cli"),
        exeDir + QStringLiteral("/../kinema-cli/kinema-cli"),
        QStringLiteral(KINEMA_CLI_BUILD_PATH),
    });
}

}  // namespace kinema::apppaths
