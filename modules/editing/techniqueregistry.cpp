#include "techniqueregistry.h"

#include "builtintechniques.h"
#include "posetreetechnique.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonValue>
#include <QLibrary>
#include <QPluginLoader>
#include <QStandardPaths>

#include <algorithm>
#include <exception>
#include <set>

namespace kinema {

namespace {

QString executableDirectory()
{
    // applicationDirPath() needs an application object; a library user (a
    // test, a tool) may not have made one yet.
    if (QCoreApplication::instance())
        return QCoreApplication::applicationDirPath();
    return QFileInfo(QStringLiteral("/proc/self/exe")).canonicalFilePath().section(QLatin1Char('/'), 0, -2);
}

// The build tree's plugin folder is searched only by programs running from
// that build tree: an installed Kinema must not pick up a developer's stale
// build, whose ABI may differ from what is installed.
bool runsFromBuildTree()
{
    const QString buildRoot = QFileInfo(QStringLiteral(KINEMA_PLUGIN_BUILD_DIR)).absolutePath();
    const QString canonicalRoot = QFileInfo(buildRoot).canonicalFilePath();
    const QString exeDir = QFileInfo(executableDirectory()).canonicalFilePath();
    if (canonicalRoot.isEmpty() || exeDir.isEmpty())
        return false;
    return exeDir == canonicalRoot || exeDir.startsWith(canonicalRoot + QLatin1Char('/'));
}

QString readString(const QJsonObject& object, const char* key)
{
    return object.value(QLatin1String(key)).toString().trimmed();
}

PluginMetadata metadataFrom(const QJsonObject& object)
{
    PluginMetadata m;
    m.id = readString(object, "id");
    m.name = readString(object, "name");
    m.version = readString(object, "version");
    m.compatVersion = readString(object, "compatVersion");
    m.category = readString(object, "category");
    m.description = readString(object, "description");
    return m;
}

// "1.0" -> {1, 0}; false for anything else ("1", "1.x", "-1.0", "1.0.0").
bool parseVersion(const QString& text, int* major, int* minor)
{
    const QStringList parts = text.split(QLatin1Char('.'));
    if (parts.size() != 2)
        return false;
    bool okMajor = false, okMinor = false;
    *major = parts[0].toInt(&okMajor);
    *minor = parts[1].toInt(&okMinor);
    return okMajor && okMinor && *major >= 0 && *minor >= 0;
}

QString providedVersion()
{
    return QStringLiteral("%1.%2").arg(kEditTechniqueApiMajor).arg(kEditTechniqueApiMinor);
}

}  // namespace

TechniqueRegistry::TechniqueRegistry()
{
    m_builtIns.push_back(std::make_unique<IntervalBarTechnique>());
    m_builtIns.push_back(std::make_unique<JointLimitsTechnique>());
    m_builtIns.push_back(std::make_unique<PoseTreeTechnique>());
}

TechniqueRegistry::~TechniqueRegistry()
{
    // Reverse order: a plugin loaded later may rely on one loaded before it.
    for (size_t i = m_loaded.size(); i-- > 0;) {
        QPluginLoader* loader = m_loaders[i].get();
        if (!loader)
            continue;  // registered by the caller, who owns its life
        try {
            m_loaded[i].technique->shutdown();
        } catch (const std::exception&) {
            // A plugin that throws on the way out must not stop the others' shutdown.
        }
        loader->unload();
    }
}

QStringList TechniqueRegistry::defaultSearchPath()
{
    QStringList candidates;
    if (runsFromBuildTree())
        candidates << QStringLiteral(KINEMA_PLUGIN_BUILD_DIR);
    const QString installDir = QStringLiteral(KINEMA_PLUGIN_INSTALL_DIR);
    candidates << (QDir::isAbsolutePath(installDir) ? installDir
                                                    : executableDirectory() + QStringLiteral("/../") + installDir);
    const QString env = qEnvironmentVariable("KINEMA_PLUGIN_PATH");
    for (const QString& entry : env.split(QLatin1Char(':'), Qt::SkipEmptyParts))
        candidates << entry;
    const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    if (!data.isEmpty())
        candidates << data + QStringLiteral("/plugins");

    QStringList folders;
    std::set<QString> seen;
    for (const QString& candidate : candidates) {
        const QFileInfo info(candidate);
        if (!info.isDir())
            continue;
        const QString canonical = info.canonicalFilePath();
        if (seen.insert(canonical).second)
            folders << canonical;
    }
    return folders;
}

QString TechniqueRegistry::incompatibility(const PluginMetadata& metadata)
{
    int major = 0, minor = 0;
    if (!parseVersion(metadata.compatVersion, &major, &minor))
        return tr("its compatVersion \"%1\" is not of the form MAJOR.MINOR").arg(metadata.compatVersion);
    if (major != kEditTechniqueApiMajor || minor > kEditTechniqueApiMinor)
        return tr("it needs plugin interface %1 but this Kinema provides %2")
            .arg(metadata.compatVersion, providedVersion());
    return {};
}

void TechniqueRegistry::loadPlugins(const QStringList& folders)
{
    for (const QString& folder : folders) {
        const QDir dir(folder);
        if (!dir.exists())
            continue;
        const QFileInfoList entries = dir.entryInfoList(QDir::Files | QDir::Readable, QDir::Name);
        for (const QFileInfo& entry : entries) {
            // READMEs, data files and the like share plugin folders; only what
            // is named like a library is a candidate.
            if (!QLibrary::isLibrary(entry.fileName()))
                continue;
            const QString path = entry.canonicalFilePath();
            // The same file reached twice (a symlink, a folder listed twice, a
            // second loadPlugins call) is the same plugin: not a duplicate.
            if (!m_seenFiles.insert(path).second)
                continue;
            loadFile(path);
        }
    }
}

void TechniqueRegistry::refuse(const QString& filePath, const PluginMetadata& metadata, const QString& reason)
{
    m_refused.push_back({filePath, metadata, reason});
}

void TechniqueRegistry::loadFile(const QString& path)
{
    auto loader = std::make_unique<QPluginLoader>(path);
    // Commands a technique pushed may sit on an undo stack that outlives the
    // registry (a window closed late); keeping the code mapped keeps their
    // vtables valid. unload() still deletes the plugin object.
    loader->setLoadHints(QLibrary::PreventUnloadHint);

    const QJsonObject raw = loader->metaData();
    if (raw.isEmpty()) {
        // Qt names the file twice ("Failed to extract plugin meta data from
        // 'F': 'F' is not ..."); the user sees the path beside the reason already.
        QString detail = loader->errorString();
        const QString quoted = QLatin1Char('\'') + path + QStringLiteral("' ");
        if (const qsizetype at = detail.lastIndexOf(quoted); at >= 0)
            detail = tr("it %1").arg(detail.mid(at + quoted.size()));
        refuse(path, {}, tr("not a Kinema plugin: %1").arg(detail));
        return;
    }
    const QString iid = raw.value(QLatin1String("IID")).toString();
    if (iid != QLatin1String(KINEMA_EDIT_TECHNIQUE_IID)) {
        refuse(path, metadataFrom(raw.value(QLatin1String("MetaData")).toObject()),
               tr("it implements the interface \"%1\", not Kinema's \"%2\"")
                   .arg(iid, QLatin1String(KINEMA_EDIT_TECHNIQUE_IID)));
        return;
    }
    const QJsonObject json = raw.value(QLatin1String("MetaData")).toObject();
    const PluginMetadata metadata = metadataFrom(json);
    QStringList missing;
    if (metadata.id.isEmpty())
        missing << QStringLiteral("id");
    if (metadata.name.isEmpty())
        missing << QStringLiteral("name");
    if (metadata.version.isEmpty())
        missing << QStringLiteral("version");
    if (metadata.compatVersion.isEmpty())
        missing << QStringLiteral("compatVersion");
    if (!missing.isEmpty()) {
        refuse(path, metadata,
               tr("its plugin.json lacks %1 (each a non-empty string)").arg(missing.join(QStringLiteral(", "))));
        return;
    }
    if (const QString why = incompatibility(metadata); !why.isEmpty()) {
        refuse(path, metadata, why);
        return;
    }
    for (const auto& builtIn : m_builtIns)
        if (builtIn->techniqueId() == metadata.id) {
            refuse(path, metadata, tr("its id \"%1\" is taken by a built-in technique").arg(metadata.id));
            return;
        }
    for (const LoadedPlugin& other : m_loaded) {
        if (other.metadata.id == metadata.id) {
            refuse(path, metadata,
                   tr("its id \"%1\" is taken by %2")
                       .arg(metadata.id, other.filePath.isEmpty() ? tr("a built-in technique") : other.filePath));
            return;
        }
    }

    if (!loader->load()) {
        refuse(path, metadata, tr("it could not be loaded: %1").arg(loader->errorString()));
        return;
    }
    QObject* instance = loader->instance();
    if (!instance) {
        refuse(path, metadata, tr("it did not create its plugin object: %1").arg(loader->errorString()));
        loader->unload();
        return;
    }
    auto* technique = qobject_cast<EditTechnique*>(instance);
    if (!technique) {
        refuse(path, metadata,
               tr("its plugin object (%1) is not an EditTechnique")
                   .arg(QString::fromLatin1(instance->metaObject()->className())));
        loader->unload();
        return;
    }
    QString error;
    bool initialized = false;
    try {
        const QString ownId = technique->techniqueId();
        if (ownId != metadata.id) {
            refuse(path, metadata,
                   tr("its technique calls itself \"%1\" but its plugin.json says \"%2\"").arg(ownId, metadata.id));
            loader->unload();
            return;
        }
        TechniqueContext context;
        context.pluginDirectory = QFileInfo(path).absolutePath();
        initialized = technique->initialize(context, &error);
    } catch (const std::exception& e) {
        error = QString::fromLocal8Bit(e.what());
    }
    if (!initialized) {
        refuse(path, metadata,
               error.isEmpty() ? tr("its initialize() failed") : tr("its initialize() failed: %1").arg(error));
        loader->unload();
        return;
    }
    m_loaded.push_back({metadata, path, instance, technique});
    m_loaders.push_back(std::move(loader));
}

bool TechniqueRegistry::registerTechnique(EditTechnique* technique, const PluginMetadata& metadata)
{
    if (!technique)
        return false;
    PluginMetadata m = metadata;
    if (m.id.isEmpty())
        m.id = technique->techniqueId();
    if (m.id.isEmpty() || m.id != technique->techniqueId() || this->technique(m.id))
        return false;
    m_loaded.push_back({m, QString(), nullptr, technique});
    m_loaders.push_back(nullptr);
    return true;
}

bool TechniqueRegistry::unregisterTechnique(EditTechnique* technique)
{
    for (size_t i = 0; i < m_loaded.size(); ++i)
        if (m_loaded[i].technique == technique && !m_loaders[i]) {
            m_loaded.erase(m_loaded.begin() + static_cast<std::ptrdiff_t>(i));
            m_loaders.erase(m_loaders.begin() + static_cast<std::ptrdiff_t>(i));
            return true;
        }
    return false;
}

EditTechnique* TechniqueRegistry::technique(const QString& id) const
{
    for (const auto& builtIn : m_builtIns)
        if (builtIn->techniqueId() == id)
            return builtIn.get();
    for (const LoadedPlugin& plugin : m_loaded)
        if (plugin.metadata.id == id)
            return plugin.technique;
    return nullptr;
}

QStringList TechniqueRegistry::techniqueIds() const
{
    QStringList ids;
    for (const LoadedPlugin& plugin : m_loaded)
        ids << plugin.metadata.id;
    ids.sort();
    return ids;
}

QStringList TechniqueRegistry::builtInTechniqueIds() const
{
    QStringList ids;
    for (const auto& builtIn : m_builtIns)
        ids << builtIn->techniqueId();
    ids.sort();
    return ids;
}

const RefusedPlugin* TechniqueRegistry::refusedPlugin(const QString& id) const
{
    for (const RefusedPlugin& plugin : m_refused)
        if (!id.isEmpty() && plugin.metadata.id == id)
            return &plugin;
    return nullptr;
}

QString TechniqueRegistry::unknownTechniqueMessage(const QString& id) const
{
    QString message = tr("unknown technique \"%1\"").arg(id);
    if (const RefusedPlugin* refused = refusedPlugin(id))
        message += tr(" (its plugin %1 was refused: %2)").arg(refused->filePath, refused->reason);
    const QStringList ids = techniqueIds();
    if (ids.isEmpty())
        message += tr("; no techniques are loaded");
    else
        message += tr("; the loaded techniques are: %1").arg(ids.join(QStringLiteral(", ")));
    return message;
}

RunResult TechniqueRegistry::runOperation(Document& document, ClipId clip, const QJsonObject& operation) const
{
    const QJsonValue idValue = operation.value(QLatin1String("technique"));
    const QString id = idValue.toString();
    if (!idValue.isString() || id.isEmpty())
        return RunResult::failure(tr("the operation has no \"technique\" (a string naming the technique to run)"));
    EditTechnique* technique = this->technique(id);
    if (!technique)
        return RunResult::failure(unknownTechniqueMessage(id));
    // Tree edits name their tree; every other technique edits the clip.
    if (!dynamic_cast<const PoseTreeTechnique*>(technique) && !document.clip(clip))
        return RunResult::failure(tr("the document has no clip %1").arg(clip));
    try {
        RunResult result = technique->run(document, clip, operation);
        if (!result.ok && result.message.isEmpty())
            result.message = tr("technique \"%1\" refused the operation").arg(id);
        return result;
    } catch (const std::exception& e) {
        // A technique's bug must not take the session down with it.
        return RunResult::failure(tr("technique \"%1\" failed: %2").arg(id, QString::fromLocal8Bit(e.what())));
    }
}

namespace {

bool isScriptedGesture(const QJsonObject& entry)
{
    return entry.contains(QLatin1String("gesture")) && !entry.contains(QLatin1String("technique"));
}

}  // namespace

QString TechniqueRegistry::entryLabel(const QJsonObject& entry)
{
    if (isScriptedGesture(entry))
        return tr("gesture %1").arg(entry.value(QLatin1String("gesture")).toString());
    return entry.value(QLatin1String("technique")).toString();
}

RunResult TechniqueRegistry::runEntry(Document& document, ClipId clip, const QJsonObject& entry) const
{
    if (!isScriptedGesture(entry))
        return runOperation(document, clip, entry);
    QString error;
    const std::optional<Gesture> gesture = Gesture::fromJson(document, clip, entry, &error);
    return gesture ? runGesture(document, *gesture) : RunResult::failure(error);
}

RunResult TechniqueRegistry::runScript(Document& document, ClipId clip, const QJsonArray& operations) const
{
    const qsizetype count = operations.size();
    for (qsizetype i = 0; i < count; ++i) {
        const QJsonValue value = operations.at(i);
        if (!value.isObject())
            return RunResult::failure(tr("operation %1 of %2 is not a JSON object").arg(i + 1).arg(count));
        const QJsonObject operation = value.toObject();
        const RunResult result = runEntry(document, clip, operation);
        if (result.ok)
            continue;
        const QString id = entryLabel(operation);
        if (id.isEmpty())
            return RunResult::failure(tr("operation %1 of %2: %3").arg(i + 1).arg(count).arg(result.message));
        return RunResult::failure(tr("operation %1 of %2 (%3): %4").arg(i + 1).arg(count).arg(id, result.message));
    }
    return RunResult::success();
}

// ------------------------------------------------------------------ gestures

std::vector<EditTechnique*> TechniqueRegistry::gestureClaimants(GestureKind kind) const
{
    std::vector<EditTechnique*> out;
    auto consider = [&](EditTechnique* technique) {
        const auto* claimant = dynamic_cast<const GestureClaimant*>(technique);
        if (!claimant)
            return;
        const std::vector<GestureKind> kinds = claimant->claimedGestures();
        if (std::find(kinds.begin(), kinds.end(), kind) != kinds.end())
            out.push_back(technique);
    };
    for (const auto& builtIn : m_builtIns)
        consider(builtIn.get());
    for (const LoadedPlugin& plugin : m_loaded)
        consider(plugin.technique);
    return out;
}

EditTechnique* TechniqueRegistry::gestureTechnique(GestureKind kind) const
{
    const std::vector<EditTechnique*> claimants = gestureClaimants(kind);
    const QString& chosen = m_routes[static_cast<size_t>(kind)];
    for (EditTechnique* technique : claimants)
        if (technique->techniqueId() == chosen)
            return technique;
    return claimants.empty() ? nullptr : claimants.front();
}

bool TechniqueRegistry::routeGesture(GestureKind kind, const QString& id)
{
    for (EditTechnique* technique : gestureClaimants(kind))
        if (technique->techniqueId() == id) {
            m_routes[static_cast<size_t>(kind)] = id;
            return true;
        }
    return false;
}

RunResult TechniqueRegistry::runGesture(Document& document, const Gesture& gesture) const
{
    EditTechnique* technique = gestureTechnique(gesture.kind);
    const auto* claimant = dynamic_cast<const GestureClaimant*>(technique);
    if (!claimant)
        return RunResult::failure(tr("no technique takes %1 gestures").arg(gestureKindName(gesture.kind)));
    if (!document.clip(gesture.clip))
        return RunResult::failure(tr("There is no clip to edit."));
    QString error;
    std::optional<QJsonObject> operation;
    try {
        operation = claimant->gestureOperation(document, gesture, &error);
    } catch (const std::exception& e) {
        return RunResult::failure(
            tr("technique \"%1\" failed: %2").arg(technique->techniqueId(), QString::fromLocal8Bit(e.what())));
    }
    if (!operation)
        return RunResult::failure(
            error.isEmpty() ? tr("technique \"%1\" refused the gesture").arg(technique->techniqueId()) : error);
    return runOperation(document, gesture.clip, *operation);
}

}  // namespace kinema
