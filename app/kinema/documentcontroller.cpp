#include "documentcontroller.h"

#include "application.h"
#include "clipimporter.h"
#include "progresstask.h"

#include <document/documentcommand.h>
#include <document/projectfile.h>
#include <editing/editscript.h>
#include <formats/bvhwriter.h>
#include <formats/formaterror.h>
#include <formats/gltfexporter.h>
#include <formats/motionio.h>

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSaveFile>
#include <QSettings>

namespace kinema {

namespace {

const QString kLastDirectoryKey = QStringLiteral("lastDirectory");

bool isProject(const QString& path)
{
    return QFileInfo(path).suffix().compare(QLatin1String(ProjectFile::kSuffix), Qt::CaseInsensitive) == 0;
}

QString projectFilter()
{
    return DocumentController::tr("Kinema projects (*.kinema)");
}

bool writeBytes(const QString& path, const QByteArray& bytes, QString* error)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        *error = file.errorString();
        return false;
    }
    return true;
}

}  // namespace

DocumentController::DocumentController(Application& application)
    : QObject(nullptr), m_app(application), m_trees(application)
{
}

QString DocumentController::askFileName(QWidget* parent, DialogMode mode, const QString& title,
                                        const QStringList& filters, const QString& defaultSuffix,
                                        const QString& suggestion)
{
    QSettings settings;
    QFileDialog dialog(parent, title);
    dialog.setObjectName(QStringLiteral("fileDialog"));
    dialog.setNameFilters(filters);
    if (mode == DialogMode::Save) {
        dialog.setAcceptMode(QFileDialog::AcceptSave);
        dialog.setFileMode(QFileDialog::AnyFile);
        dialog.setDefaultSuffix(defaultSuffix);
    } else {
        dialog.setAcceptMode(QFileDialog::AcceptOpen);
        dialog.setFileMode(QFileDialog::ExistingFile);
    }
    const QString lastDirectory = settings.value(kLastDirectoryKey, QDir::homePath()).toString();
    dialog.setDirectory(lastDirectory);
    if (!suggestion.isEmpty())
        dialog.selectFile(QFileInfo(suggestion).isAbsolute() ? suggestion : QDir(lastDirectory).filePath(suggestion));
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty())
        return {};
    const QString chosen = dialog.selectedFiles().constFirst();
    settings.setValue(kLastDirectoryKey, QFileInfo(chosen).absolutePath());
    return chosen;
}

void DocumentController::showError(QWidget* parent, const QString& title, const QString& text)
{
    QMessageBox box(QMessageBox::Critical, title, text, QMessageBox::Ok, parent);
    box.setObjectName(QStringLiteral("errorMessage"));
    box.exec();
}

bool DocumentController::maybeSave(QWidget* parent)
{
    Document& document = m_app.document();
    if (!document.isModified())
        return true;
    const QString name = document.fileName().isEmpty() ? tr("Untitled") : QFileInfo(document.fileName()).fileName();
    QMessageBox box(QMessageBox::Warning, tr("Kinema"), tr("“%1” has unsaved changes.").arg(name),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, parent);
    box.setObjectName(QStringLiteral("saveChangesMessage"));
    box.setInformativeText(tr("Do you want to save them before closing the document?"));
    box.setDefaultButton(QMessageBox::Save);
    switch (box.exec()) {
    case QMessageBox::Save:
        return save(parent);
    case QMessageBox::Discard:
        return true;
    default:
        return false;
    }
}

bool DocumentController::newDocument(QWidget* parent)
{
    if (!maybeSave(parent))
        return false;
    m_app.document().clear();
    m_app.document().setFileName({});
    return true;
}

bool DocumentController::open(QWidget* parent)
{
    if (!maybeSave(parent))
        return false;
    QStringList patterns{QStringLiteral("*.") + QLatin1String(ProjectFile::kSuffix), QStringLiteral("*.kptree.json")};
    for (const std::string& format : readableFormats())
        patterns << QStringLiteral("*.") + QString::fromStdString(format);
    QStringList filters{tr("Projects, pose trees and motion files (%1)").arg(patterns.join(QLatin1Char(' '))),
                        projectFilter(), PoseTreeFiles::nameFilter()};
    filters << ClipImporter::nameFilters();
    const QString path = askFileName(parent, DialogMode::Open, tr("Open"), filters, {});
    if (path.isEmpty())
        return false;
    return openAny(parent, path);
}

bool DocumentController::openAny(QWidget* parent, const QString& path)
{
    if (PoseTreeFiles::isTreeFile(path)) {
        if (!m_trees.openTree(parent, path))
            return false;
        m_recent.add(path);
        emit statusMessage(tr("Opened %1").arg(QFileInfo(path).fileName()));
        return true;
    }
    return isProject(path) ? openProject(parent, path) : openClip(parent, path);
}

bool DocumentController::openFile(QWidget* parent, const QString& path)
{
    if (!isProject(path))
        return importFile(parent, path);
    if (!maybeSave(parent))
        return false;
    return openProject(parent, path);
}

bool DocumentController::openRecent(QWidget* parent, const QString& path)
{
    if (!QFileInfo(path).isFile()) {
        showError(
            parent, tr("Open Recent"),
            tr("“%1” is no longer there; it was removed from the recent files.").arg(QDir::toNativeSeparators(path)));
        m_recent.remove(path);
        return false;
    }
    if (!maybeSave(parent))
        return false;
    return openAny(parent, path);
}

bool DocumentController::openProject(QWidget* parent, const QString& path)
{
    QString error;
    std::vector<Clip> clips;
    std::vector<DocumentTree> trees;
    QCborMap viewState;
    bool loaded = false;
    ProgressTask task(parent, tr("Opening “%1”…").arg(QFileInfo(path).fileName()));
    task.run([&](const ProgressTask::Report& report) {
        report(-1.0);
        loaded = ProjectFile::load(path, &clips, &trees, &viewState, &error);
    });
    if (!loaded) {
        showError(parent, tr("Open Project"),
                  tr("Could not open “%1”.").arg(QDir::toNativeSeparators(path)) + QLatin1Char('\n') + error);
        return false;
    }
    Document& document = m_app.document();
    document.reset(std::move(clips), std::move(trees), viewState, QFileInfo(path).absoluteFilePath());
    if (!document.clipIds().empty())
        document.selection().setClip(document.firstClip());
    m_app.applyViewState(viewState);
    m_recent.add(path);
    emit statusMessage(tr("Opened %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool DocumentController::openClip(QWidget* parent, const QString& path)
{
    QStringList warnings;
    std::optional<Clip> clip = readClip(parent, path, tr("Open"), &warnings);
    if (!clip)
        return false;
    std::vector<Clip> clips;
    clips.push_back(std::move(*clip));
    Document& document = m_app.document();
    // Named by the clip's file, so the windows are titled by it; Save still
    // asks for a project name (the name is not a project's).
    document.reset(std::move(clips), {}, RecentFiles::canonicalPath(path));
    document.selection().setClip(document.firstClip());
    m_recent.add(path);
    reportDone(tr("Opened %1").arg(QFileInfo(path).fileName()), warnings);
    return true;
}

std::optional<Clip> DocumentController::readClip(QWidget* parent, const QString& path, const QString& title,
                                                 QStringList* warnings)
{
    ClipImporter importer(parent);
    ClipImporter::Result result = importer.import(path);
    if (!result.clip && result.truncation && result.truncation->completeFrames > 0) {
        const int complete = result.truncation->completeFrames;
        QMessageBox box(QMessageBox::Question, title,
                        tr("“%1” ends after %n of %2 frames. Import the %n complete frames?", nullptr, complete)
                            .arg(QFileInfo(path).fileName(), QString::number(result.truncation->declaredFrames)),
                        QMessageBox::Yes | QMessageBox::No, parent);
        box.setObjectName(QStringLiteral("truncatedMessage"));
        box.setInformativeText(result.error);
        box.setDefaultButton(QMessageBox::Yes);
        if (box.exec() != QMessageBox::Yes)
            return std::nullopt;
        result = importer.import(path, true);
    }
    if (!result.clip) {
        if (!result.error.isEmpty())
            showError(parent, title, result.error);
        return std::nullopt;
    }
    *warnings = result.warnings;
    return std::move(result.clip);
}

void DocumentController::reportDone(const QString& done, const QStringList& warnings)
{
    emit statusMessage(warnings.isEmpty() ? done : tr("%1. Warning: %2").arg(done, warnings.join(QLatin1String("; "))));
}

bool DocumentController::openSample(QWidget* parent)
{
    const QString sample = m_app.samplePath();
    if (sample.isEmpty()) {
        showError(parent, tr("Kinema"), tr("The sample clip walk.bvh was not found in Kinema's installation."));
        return false;
    }
    QStringList warnings;
    std::optional<Clip> clip = readClip(parent, sample, tr("Kinema"), &warnings);
    if (!clip)
        return false;
    std::vector<Clip> clips;
    clips.push_back(std::move(*clip));
    Document& document = m_app.document();
    document.reset(std::move(clips), {}, {});
    document.selection().setClip(document.firstClip());
    return true;
}

bool DocumentController::importClip(QWidget* parent)
{
    const QString path = askFileName(parent, DialogMode::Open, tr("Import Clip"), ClipImporter::nameFilters(), {});
    if (path.isEmpty())
        return false;
    return importFile(parent, path);
}

bool DocumentController::importFile(QWidget* parent, const QString& path)
{
    if (PoseTreeFiles::isTreeFile(path)) {
        if (!m_trees.importTree(parent, path))
            return false;
        m_recent.add(path);
        emit statusMessage(tr("Imported %1").arg(QFileInfo(path).fileName()));
        return true;
    }
    QStringList warnings;
    std::optional<Clip> clip = readClip(parent, path, tr("Import Clip"), &warnings);
    if (!clip)
        return false;
    Document& document = m_app.document();
    auto* command = new AddClipCommand(document, std::move(*clip));
    document.undoStack().push(command);
    document.selection().setClip(command->clipId());
    m_recent.add(path);
    reportDone(tr("Imported %1").arg(QFileInfo(path).fileName()), warnings);
    return true;
}

bool DocumentController::save(QWidget* parent)
{
    const QString fileName = m_app.document().fileName();
    if (fileName.isEmpty() || !isProject(fileName))
        return saveAs(parent);
    return saveProject(parent, fileName);
}

bool DocumentController::saveAs(QWidget* parent)
{
    const Document& document = m_app.document();
    QString suggestion = document.fileName();
    if (!suggestion.isEmpty() && !isProject(suggestion)) {
        // A document opened from a clip: a project beside it, never over it.
        const QFileInfo clip(suggestion);
        suggestion =
            clip.dir().filePath(clip.completeBaseName() + QLatin1Char('.') + QLatin1String(ProjectFile::kSuffix));
    }
    if (suggestion.isEmpty() && !document.clipIds().empty())
        suggestion = document.clip(document.firstClip())->name + QLatin1Char('.') + QLatin1String(ProjectFile::kSuffix);
    const QString path = askFileName(parent, DialogMode::Save, tr("Save Project As"), {projectFilter()},
                                     QString::fromLatin1(ProjectFile::kSuffix), suggestion);
    if (path.isEmpty())
        return false;
    return saveProject(parent, path);
}

bool DocumentController::saveProject(QWidget* parent, const QString& path)
{
    Document& document = m_app.document();
    // The trees first: a tree's files are its own, and a project saved
    // without them would name trees that are not on disk.
    if (!m_trees.saveTrees(parent))
        return false;
    document.setViewState(m_app.collectViewState());
    QString error;
    if (!ProjectFile::save(document, path, &error)) {
        const QString kept =
            QFileInfo::exists(path) ? tr("The file on disk was left as it was.") : tr("Nothing was written.");
        showError(parent, tr("Save Project"),
                  tr("Could not save “%1”.").arg(QDir::toNativeSeparators(path)) + QLatin1Char('\n') + error +
                      QLatin1Char('\n') + kept);
        return false;
    }
    document.setFileName(QFileInfo(path).absoluteFilePath());
    document.undoStack().setClean();
    m_recent.add(path);
    emit statusMessage(tr("Saved %1").arg(QFileInfo(path).fileName()));
    return true;
}

ClipId DocumentController::exportedClip() const
{
    const Document& document = m_app.document();
    const ClipId selected = document.selection().clip();
    return document.clip(selected) ? selected : document.firstClip();
}

bool DocumentController::exportClip(QWidget* parent)
{
    const ClipId clip = exportedClip();
    if (clip == kNoClip) {
        showError(parent, tr("Export Clip"), tr("There is no clip to export."));
        return false;
    }
    const QString path = askFileName(parent, DialogMode::Save, tr("Export Clip"),
                                     {tr("BVH (*.bvh)"), tr("glTF binary (*.glb)"), tr("glTF (*.gltf)")},
                                     QStringLiteral("bvh"), m_app.document().clip(clip)->name + QStringLiteral(".bvh"));
    if (path.isEmpty())
        return false;
    return exportClipTo(parent, clip, path);
}

bool DocumentController::exportClipTo(QWidget* parent, ClipId clipId, const QString& path)
{
    const Clip* clip = m_app.document().clip(clipId);
    if (!clip)
        return false;
    const QString suffix = QFileInfo(path).suffix().toLower();
    QString error;
    bool ok = false;
    try {
        if (suffix == QLatin1String("bvh")) {
            ok = writeBytes(path, QByteArray::fromStdString(BvhWriter::toText(clip->motion)), &error);
        } else if (suffix == QLatin1String("glb")) {
            const std::vector<std::uint8_t> glb = GltfExporter::toGlb(clip->motion);
            ok = writeBytes(path, QByteArray(reinterpret_cast<const char*>(glb.data()), qsizetype(glb.size())), &error);
        } else if (suffix == QLatin1String("gltf")) {
            GltfExporter::writeFile(clip->motion, path.toStdString(), GltfExporter::Format::Gltf);
            ok = true;
        } else {
            error = tr("Kinema exports BVH (.bvh), glTF binary (.glb) and glTF (.gltf) files.");
        }
    } catch (const FormatError& e) {
        error = QString::fromStdString(e.reason());
    } catch (const std::exception& e) {
        error = QString::fromLocal8Bit(e.what());
    }
    if (!ok) {
        showError(parent, tr("Export Clip"),
                  tr("Could not export “%1” to “%2”.").arg(clip->name, QDir::toNativeSeparators(path)) +
                      QLatin1Char('\n') + error);
        return false;
    }
    emit statusMessage(tr("Exported %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool DocumentController::saveEditScript(QWidget* parent)
{
    if (editScript(m_app.document()).isEmpty()) {
        QMessageBox box(QMessageBox::Information, tr("Save Edit Script"),
                        tr("There are no edits to record yet. Edits that undo has taken back are not recorded."),
                        QMessageBox::Ok, parent);
        box.setObjectName(QStringLiteral("noEditsMessage"));
        box.exec();
        return false;
    }
    const QString path = askFileName(parent, DialogMode::Save, tr("Save Edit Script"), {tr("Edit scripts (*.json)")},
                                     QStringLiteral("json"));
    if (path.isEmpty())
        return false;
    return saveEditScriptTo(parent, path);
}

bool DocumentController::saveEditScriptTo(QWidget* parent, const QString& path)
{
    const EditScript script(editScript(m_app.document()));
    EditScriptError error;
    if (!script.writeFile(path, &error)) {
        showError(parent, tr("Save Edit Script"),
                  tr("Could not save “%1”.").arg(QDir::toNativeSeparators(path)) + QLatin1Char('\n') + error.message());
        return false;
    }
    emit statusMessage(
        tr("Saved the edit script %1 (%n operations)", nullptr, int(script.size())).arg(QFileInfo(path).fileName()));
    return true;
}

}  // namespace kinema
