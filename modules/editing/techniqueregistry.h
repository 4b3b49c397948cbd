#pragma once

#include "edittechnique.h"
#include "gesture.h"

#include <editing/editingexport.h>

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>
#include <QStringList>

#include <array>
#include <memory>
#include <set>
#include <vector>

class QPluginLoader;

namespace kinema {

// What plugin.json says about a plugin (read before its library is loaded).
struct PluginMetadata {
    QString id;
    QString name;
    QString version;
    QString compatVersion;
    QString category;
    QString description;
};

struct LoadedPlugin {
    PluginMetadata metadata;
    QString filePath;
    QObject* instance = nullptr;  // owned by Qt's plugin loader
    EditTechnique* technique = nullptr;
};

struct RefusedPlugin {
    QString filePath;
    PluginMetadata metadata;  // what could be read (may be empty)
    QString reason;           // readable by a user
};

// The techniques of one session: the built-in ones (the shell's own edits,
// builtintechniques.h), plugins found on the search path, and any registered
// directly (tests). Not a singleton: the application owns one and hands it to
// whoever needs it.
//
// It also routes gestures: each kind goes to one technique that claims it
// (GestureClaimant), so pose edits, bar drags and the rest can belong to
// different techniques at once.
class KINEMA_EDITING_EXPORT TechniqueRegistry {
    Q_DECLARE_TR_FUNCTIONS(kinema::TechniqueRegistry)

public:
    TechniqueRegistry();
    // Shuts every loaded plugin down in reverse load order, then unloads it:
    // its plugin object is deleted, but its code stays mapped, so commands of
    // its techniques still on an undo stack stay valid.
    ~TechniqueRegistry();
    TechniqueRegistry(const TechniqueRegistry&) = delete;
    TechniqueRegistry& operator=(const TechniqueRegistry&) = delete;

    // Folders searched by loadPlugins(), in order: the build tree's plugin
    // folder (only for a program that runs from that build tree), the install
    // tree's (relative to the executable), each entry of $KINEMA_PLUGIN_PATH
    // (split on ':'), the user's data folder ("plugins" under
    // QStandardPaths::AppDataLocation). Folders that do not exist are skipped,
    // a folder listed twice is searched once; paths are canonical.
    static QStringList defaultSearchPath();

    // Loads every plugin in `folders` (default: defaultSearchPath()). Each file
    // is checked before it is loaded: a library that is not a Qt plugin, has
    // another IID, lacks id/name/version/compatVersion, needs a newer or other
    // interface version, repeats an id already loaded, or fails to load or to
    // initialize is refused with a reason, and loading goes on. Only files
    // named like a shared library are looked at (a README is skipped, a text
    // file named *.so is refused); a file reached twice (a symlink, a folder
    // listed twice, a second call) counts once.
    void loadPlugins(const QStringList& folders = defaultSearchPath());

    // A technique the caller owns (a test double, a built-in); refused (false)
    // when its id is taken. An empty metadata.id takes techniqueId(); a
    // metadata.id other than techniqueId() is refused. The registry neither
    // initializes nor shuts down such a technique: its owner runs its life.
    bool registerTechnique(EditTechnique* technique, const PluginMetadata& metadata);
    // Takes back a technique registerTechnique() took (its owner is about to
    // let it go); false for anything else, loaded plugins included.
    bool unregisterTechnique(EditTechnique* technique);

    const std::vector<LoadedPlugin>& loaded() const { return m_loaded; }
    const std::vector<RefusedPlugin>& refused() const { return m_refused; }
    // A built-in, loaded or registered technique.
    EditTechnique* technique(const QString& id) const;
    QStringList techniqueIds() const;  // of every loaded or registered technique, sorted
    QStringList builtInTechniqueIds() const;
    // The refused plugin whose plugin.json gave `id`, else nullptr: tells a user
    // why the technique an operation names is missing.
    const RefusedPlugin* refusedPlugin(const QString& id) const;
    // "unknown technique ..." naming the loaded techniques and, when the
    // technique's plugin was refused, why.
    QString unknownTechniqueMessage(const QString& id) const;

    // Runs one operation {"technique": ID, ...parameters} on `clip`.
    RunResult runOperation(Document& document, ClipId clip, const QJsonObject& operation) const;
    // One entry of an edit script: an operation, or a scripted gesture
    // {"gesture": KIND, ...} run as the gesture (Gesture::fromJson).
    RunResult runEntry(Document& document, ClipId clip, const QJsonObject& entry) const;
    // How messages name an entry: its technique, or "gesture KIND".
    static QString entryLabel(const QJsonObject& entry);
    // Runs operations in order; stops at the first failure, whose message
    // names the operation's index ("operation 2 of 3 (technique): ...", counted
    // from 1). The operations that ran stay applied, each its own command.
    // An entry {"gesture": KIND, ...} (Gesture::toJson) runs as that gesture.
    RunResult runScript(Document& document, ClipId clip, const QJsonArray& operations) const;

    // --- gestures ---
    // The techniques that claim `kind`, built-ins first, then in load order.
    std::vector<EditTechnique*> gestureClaimants(GestureKind kind) const;
    // Where gestures of `kind` go: the technique chosen with routeGesture(),
    // else the first claimant; nullptr when nothing claims the kind.
    EditTechnique* gestureTechnique(GestureKind kind) const;
    bool handlesGesture(GestureKind kind) const { return gestureTechnique(kind) != nullptr; }
    // Sends `kind` to technique `id`; false (nothing changes) when it does
    // not claim the kind.
    bool routeGesture(GestureKind kind, const QString& id);
    // Runs `gesture` as the operation its technique makes of it.
    RunResult runGesture(Document& document, const Gesture& gesture) const;

    // Checks metadata against this build; empty when compatible.
    static QString incompatibility(const PluginMetadata& metadata);

private:
    void loadFile(const QString& path);
    void refuse(const QString& filePath, const PluginMetadata& metadata, const QString& reason);

    std::vector<LoadedPlugin> m_loaded;
    std::vector<RefusedPlugin> m_refused;
    std::vector<std::unique_ptr<QPluginLoader>> m_loaders;  // one per m_loaded entry; null when registered
    std::set<QString> m_seenFiles;                          // canonical paths already looked at
    std::vector<std::unique_ptr<EditTechnique>> m_builtIns;
    std::array<QString, kGestureKindCount> m_routes;  // chosen technique per kind; empty: the first claimant
};

}  // namespace kinema
