#include "clipimporter.h"

#include "apppaths.h"
#include "progresstask.h"

#include <formats/bvhreader.h>
#include <formats/formaterror.h>

#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>

namespace kinema {

namespace {

constexpr int kPollMs = 100;
constexpr int kMaxStderrChars = 4000;

QString suffixOf(const QString& path)
{
    return QFileInfo(path).suffix().toLower();
}

QString tail(QString text)
{
    text = text.trimmed();
    if (text.size() > kMaxStderrChars)
        text = QStringLiteral("…") + text.right(kMaxStderrChars);
    return text;
}

// The range of the overall progress bar one stage of the import covers.
ProgressTask::Report stage(const ProgressTask::Report& report, double from, double to)
{
    return [report, from, to](double f) { return report(f < 0.0 ? -1.0 : from + (to - from) * f); };
}

}  // namespace

bool ClipImporter::canImport(const QString& path)
{
    return suffixOf(path) == QLatin1String("bvh") || needsChildProcess(path);
}

bool ClipImporter::needsChildProcess(const QString& path)
{
    static const QStringList kAssimpSuffixes = {QStringLiteral("fbx"), QStringLiteral("gltf"), QStringLiteral("glb"),
                                                QStringLiteral("dae")};
    return kAssimpSuffixes.contains(suffixOf(path));
}

QStringList ClipImporter::nameFilters()
{
    return {tr("Motion files (*.bvh *.fbx *.gltf *.glb *.dae)"),
            tr("BVH (*.bvh)"),
            tr("FBX (*.fbx)"),
            tr("glTF (*.gltf *.glb)"),
            tr("Collada (*.dae)"),
            tr("All files (*)")};
}

ClipImporter::Result ClipImporter::import(const QString& path)
{
    Result result;
    const QFileInfo info(path);
    const QString fileName = info.fileName();
    if (!info.isFile()) {
        result.error = tr("“%1” does not exist or is not a file.").arg(path);
        return result;
    }
    if (!canImport(path)) {
        result.error = tr("Kinema cannot import “%1”: the file is not BVH, FBX, glTF, GLB or Collada.").arg(fileName);
        return result;
    }

    QString bvhPath = info.absoluteFilePath();
    QTemporaryDir scratch;
    QString cli;
    if (needsChildProcess(path)) {
        cli = apppaths::kinemaCli();
        if (cli.isEmpty()) {
            result.error = tr("Cannot import “%1”: the importer kinema-cli was not found next to kinema "
                              "(or where the KINEMA_CLI environment variable points).")
                               .arg(fileName);
            return result;
        }
        if (!scratch.isValid()) {
            result.error =
                tr("Cannot import “%1”: no temporary folder could be made (%2).").arg(fileName, scratch.errorString());
            return result;
        }
        bvhPath = scratch.filePath(QStringLiteral("converted.bvh"));
    }

    ProgressTask task(m_parent, tr("Importing “%1”…").arg(fileName));
    bool prepareCancelled = false;
    try {
        const bool finished = task.run([&](const ProgressTask::Report& report) {
            double readFrom = 0.0;
            if (!cli.isEmpty()) {
                readFrom = 0.3;
                QProcess child;
                child.setProgram(cli);
                child.setArguments({QStringLiteral("convert"), info.absoluteFilePath(), bvhPath});
                child.start();
                if (!child.waitForStarted()) {
                    result.error = tr("Cannot import “%1”: the importer %2 did not start (%3).")
                                       .arg(fileName, cli, child.errorString());
                    return;
                }
                while (!child.waitForFinished(kPollMs)) {
                    if (!report(-1.0)) {
                        child.kill();
                        child.waitForFinished();
                        return;
                    }
                }
                const QString errors = tail(QString::fromLocal8Bit(child.readAllStandardError()));
                if (child.exitStatus() == QProcess::CrashExit) {
                    result.error =
                        tr("The importer crashed while reading “%1”. Your session is not affected.").arg(fileName);
                    if (!errors.isEmpty())
                        result.error += QLatin1Char('\n') + tr("Importer output:") + QLatin1Char('\n') + errors;
                    return;
                }
                if (child.exitCode() != 0) {
                    result.error =
                        tr("The importer could not read “%1” (exit code %2).").arg(fileName).arg(child.exitCode());
                    if (!errors.isEmpty())
                        result.error += QLatin1Char('\n') + errors;
                    return;
                }
                if (!QFileInfo(bvhPath).isFile()) {
                    result.error = tr("The importer finished without writing a clip for “%1”.").arg(fileName);
                    if (!errors.isEmpty())
                        result.error += QLatin1Char('\n') + errors;
                    return;
                }
            }
            BvhReader::Options options;
            options.progress = stage(report, readFrom, readFrom + 0.2);
            Motion motion = BvhReader::readFile(bvhPath.toStdString(), options);
            result.clip = prepareClip(std::move(motion), info.completeBaseName(), info.absoluteFilePath(),
                                      stage(report, readFrom + 0.2, 1.0), &prepareCancelled);
        });
        if (!finished || prepareCancelled) {
            result = Result{};
            result.cancelled = true;
        }
    } catch (const FormatError& e) {
        result = Result{};
        if (e.kind() == FormatError::Kind::Cancelled) {
            result.cancelled = true;
        } else {
            // The converted file's temporary path means nothing to the user.
            QString reason = QString::fromStdString(e.reason());
            const QString where =
                e.line() > 0 && cli.isEmpty() ? tr("%1, line %2").arg(fileName).arg(e.line()) : fileName;
            result.error = tr("Cannot import “%1”: %2").arg(where, reason);
        }
    } catch (const std::bad_alloc&) {
        result = Result{};
        result.error = tr("Cannot import “%1”: not enough memory.").arg(fileName);
    } catch (const std::exception& e) {
        result = Result{};
        result.error = tr("Cannot import “%1”: %2").arg(fileName, QString::fromLocal8Bit(e.what()));
    }
    return result;
}

}  // namespace kinema
