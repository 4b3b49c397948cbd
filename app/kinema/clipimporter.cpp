#include "clipimporter.h"

#include "apppaths.h"
#include "progresstask.h"

#include <formats/bvhreader.h>
#include <formats/formaterror.h>
#include <formats/motionio.h>

#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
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

// "“walk.bvh”, line 12: what" (the quote closes on the file name), or
// without a line.
QString located(const QString& fileName, int line, const QString& what)
{
    return line > 0 ? ClipImporter::tr("“%1”, line %2: %3").arg(fileName, QString::number(line), what)
                    : ClipImporter::tr("“%1”: %2").arg(fileName, what);
}

// The child's refusal of a truncated file, as kinema-cli prints it (main.cpp:
// the reader's "ends after N of the M frames" and the --allow-truncated hint).
std::optional<Truncation> childTruncation(const QString& errors)
{
    static const QRegularExpression ends(QStringLiteral("ends after (\\d+) of the (\\d+) frames"));
    static const QRegularExpression hint(QStringLiteral("--allow-truncated reads its (\\d+) complete frames"));
    const QRegularExpressionMatch counts = ends.match(errors);
    if (!counts.hasMatch() || !hint.match(errors).hasMatch())
        return std::nullopt;
    return Truncation{counts.captured(1).toInt(), counts.captured(2).toLongLong()};
}

// The range of the overall progress bar one stage of the import covers.
ProgressTask::Report stage(const ProgressTask::Report& report, double from, double to)
{
    return [report, from, to](double f) { return report(f < 0.0 ? -1.0 : from + (to - from) * f); };
}

}  // namespace

bool ClipImporter::canImport(const QString& path)
{
    return canReadMotion(path.toStdString());
}

bool ClipImporter::needsChildProcess(const QString& path)
{
    return canImport(path) && suffixOf(path) != QLatin1String("bvh");
}

QStringList ClipImporter::nameFilters()
{
    QStringList patterns;
    for (const std::string& format : readableFormats())
        patterns << QStringLiteral("*.") + QString::fromStdString(format);
    return {tr("Motion files (%1)").arg(patterns.join(QLatin1Char(' '))),
            tr("BVH (*.bvh)"),
            tr("FBX (*.fbx)"),
            tr("glTF (*.gltf *.glb)"),
            tr("Collada (*.dae)"),
            tr("All files (*)")};
}

ClipImporter::Result ClipImporter::import(const QString& path, bool allowTruncated)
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
                QStringList arguments{QStringLiteral("convert"), info.absoluteFilePath(), bvhPath};
                if (allowTruncated)
                    arguments << QStringLiteral("--allow-truncated");
                child.setArguments(arguments);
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
                    result.truncation = childTruncation(errors);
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
            std::vector<FormatWarning> warnings;
            BvhReader::Options options;
            options.progress = stage(report, readFrom, readFrom + 0.2);
            options.allowTruncated = allowTruncated;
            options.warnings = &warnings;
            Motion motion = BvhReader::readFile(bvhPath.toStdString(), options);
            for (const FormatWarning& warning : warnings)
                result.warnings << located(fileName, warning.line, QString::fromStdString(warning.reason));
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
            // The converted file's temporary path and lines mean nothing to the user.
            const int line = cli.isEmpty() ? e.line() : 0;
            const QString reason = QString::fromStdString(e.reason());
            result.error = line > 0 ? tr("Cannot import “%1”, line %2: %3").arg(fileName, QString::number(line), reason)
                                    : tr("Cannot import “%1”: %2").arg(fileName, reason);
            result.truncation = e.truncation();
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
