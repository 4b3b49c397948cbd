// The editing commands: apply runs edit techniques headless, through the same
// entry the GUI uses (TechniqueRegistry::runOperation on a Document); plugins
// says which techniques this installation has and why others were refused.

#include "commands.h"

#include <document/documentcommand.h>
#include <editing/editscript.h>
#include <editing/techniqueregistry.h>
#include <formats/motionio.h>

#include <QFileInfo>
#include <QJsonArray>

#include <cstdio>
#include <set>

namespace kinema::cli {

namespace {

std::string text(const QString& s)
{
    return s.toStdString();
}

std::string joined(const std::vector<std::string>& words)
{
    std::string line;
    for (const auto& word : words)
        line.append(line.empty() ? "" : " ").append(word);
    return line;
}

// --op syntax errors are typing errors, so they read as usage errors do.
std::string operationError(const EditScriptError& error)
{
    if (error.kind != EditScriptError::Kind::Syntax || error.line <= 0)
        return text(error.source + QStringLiteral(": ") + error.reason);
    const QString where = error.line > 1 ? QStringLiteral("line %1, column %2").arg(error.line).arg(error.column)
                                         : QStringLiteral("column %1").arg(error.column);
    return text(QStringLiteral("%1 is not valid JSON (at %2): %3").arg(error.source, where, error.reason));
}

void printRefused(const TechniqueRegistry& registry)
{
    for (const RefusedPlugin& plugin : registry.refused())
        std::fprintf(stderr, "kinema-cli: plugin %s refused: %s\n", plugin.filePath.toStdString().c_str(),
                     plugin.reason.toStdString().c_str());
}

// Before the clip is read and analysed: every operation must name a technique
// that loaded. When its plugin was refused, the message says why.
void checkTechniques(const TechniqueRegistry& registry, const QJsonArray& operations, bool verbose)
{
    for (qsizetype i = 0; i < operations.size(); ++i) {
        const QJsonObject entry = operations[i].toObject();
        if (!entry.contains(QLatin1String("technique")) && entry.contains(QLatin1String("gesture"))) {
            // A scripted gesture goes to whichever technique takes its kind.
            const QString name = entry.value(QLatin1String("gesture")).toString();
            const auto kind = gestureKindFromName(name);
            if (kind && registry.handlesGesture(*kind))
                continue;
            throw ExitError(kExitBadInput,
                            text(QStringLiteral("operation %1 of %2: %3")
                                     .arg(i + 1)
                                     .arg(operations.size())
                                     .arg(kind ? QStringLiteral("no technique takes %1 gestures").arg(name)
                                               : QStringLiteral("unknown gesture \"%1\"").arg(name))));
        }
        const QString id = entry.value(QLatin1String("technique")).toString();
        if (registry.technique(id))
            continue;
        std::string message = text(QStringLiteral("operation %1 of %2: ").arg(i + 1).arg(operations.size()) +
                                   registry.unknownTechniqueMessage(id));
        if (!registry.refusedPlugin(id) && !registry.refused().empty() && !verbose)
            message +=
                " (" + std::to_string(registry.refused().size()) + " plugin(s) were refused; --verbose lists them)";
        throw ExitError(kExitBadInput, message);
    }
}

// What one operation changed, from the commands it pushed.
QJsonObject describe(const Document& document, ClipId clipId, const QJsonObject& operation, int firstCommand,
                     int endCommand)
{
    QJsonArray commands, spans;
    std::set<int> joints;
    const QUndoStack& stack = document.undoStack();
    for (int i = firstCommand; i < endCommand; ++i) {
        const QUndoCommand* command = stack.command(i);
        commands.append(command->text());
        if (const auto* edit = dynamic_cast<const MotionEditCommand*>(command)) {
            for (const FrameSpan& span : edit->delta().spans())
                spans.append(QJsonArray{span.first, span.end() - 1});
            for (int j : edit->delta().joints().indices())
                joints.insert(j);
        }
    }
    QJsonArray jointNames;
    if (const Clip* clip = document.clip(clipId))
        for (int j : joints)
            jointNames.append(QString::fromStdString(clip->motion.skeleton().joint(j).name));
    return QJsonObject{{"technique", TechniqueRegistry::entryLabel(operation)},
                       {"commands", commands},
                       {"frames", spans},
                       {"joints", jointNames}};
}

std::string describeText(const QJsonObject& summary)
{
    std::string line;
    for (const auto& command : summary["commands"].toArray())
        line.append(line.empty() ? "" : "; ").append(text(command.toString()));
    QStringList spans, joints;
    for (const auto& span : summary["frames"].toArray())
        spans << QStringLiteral("%1..%2").arg(span.toArray()[0].toInt()).arg(span.toArray()[1].toInt());
    for (const auto& joint : summary["joints"].toArray())
        joints << joint.toString();
    if (!spans.isEmpty())
        line.append(", frames ").append(text(spans.join(QStringLiteral(" "))));
    if (!joints.isEmpty())
        line.append(", joints ").append(text(joints.join(QStringLiteral(" "))));
    return line.empty() ? "no change" : line;
}

QJsonObject pluginJson(const PluginMetadata& m)
{
    return QJsonObject{{"id", m.id},
                       {"name", m.name},
                       {"version", m.version},
                       {"compatVersion", m.compatVersion},
                       {"category", m.category},
                       {"description", m.description}};
}

}  // namespace

QJsonArray readOperations(const CliArgs& args)
{
    args.exclusive({"op", "script"});
    QJsonArray operations;
    const std::vector<std::string> ops = args.values("op");
    if (!ops.empty()) {
        for (size_t i = 0; i < ops.size(); ++i) {
            EditScriptError error;
            const std::optional<QJsonObject> op = EditScript::parseOperation(
                QByteArray::fromStdString(ops[i]), QStringLiteral("--op %1").arg(i + 1), &error);
            if (!op)
                throw UsageError(operationError(error));
            operations.append(*op);
        }
        return operations;
    }
    if (const auto path = args.value("script")) {
        EditScriptError error;
        const std::optional<EditScript> script = EditScript::readFile(QString::fromStdString(*path), &error);
        if (!script)
            throw ExitError(error.kind == EditScriptError::Kind::Io ? kExitIo : kExitBadInput, text(error.message()));
        return script->operations();
    }
    throw UsageError("give the operations to apply: --op JSON (repeatable) or --script FILE.json");
}

int runApply(const CliArgs& args)
{
    args.expectPositionals(1, 1);
    const std::string in = args.positional(0, "IN");
    const auto out = args.value("output");
    if (!out)
        throw UsageError("missing -o OUT (the file to write)");
    if (!canReadMotion(in))
        throw UsageError("cannot read '" + in + "': the input formats are " + joined(readableFormats()));
    if (!canWriteMotion(*out))
        throw UsageError("cannot write '" + *out + "': the output formats are " + joined(writableFormats()));
    const QJsonArray operations = readOperations(args);
    const bool verbose = args.flag("verbose");

    // Declared before the document, so the document and the commands its
    // techniques pushed go first.
    TechniqueRegistry registry;
    registry.loadPlugins();
    if (verbose) {
        for (const LoadedPlugin& plugin : registry.loaded())
            std::fprintf(stderr, "kinema-cli: plugin %s %s loaded from %s\n", text(plugin.metadata.id).c_str(),
                         text(plugin.metadata.version).c_str(), text(plugin.filePath).c_str());
        printRefused(registry);
    }
    checkTechniques(registry, operations, verbose);

    Motion motion = loadMotion(in, args);
    const int frames = motion.frameCount();
    const QString source = QString::fromStdString(in);
    Document document;
    ClipId clipId = kNoClip;
    {
        Progress progress("key poses");
        auto* add = new AddClipCommand(document, prepareClip(std::move(motion), QFileInfo(source).completeBaseName(),
                                                             source, progress.callback()));
        document.undoStack().push(add);
        clipId = add->clipId();
    }

    QJsonArray applied;
    const qsizetype count = operations.size();
    for (qsizetype i = 0; i < count; ++i) {
        const QJsonObject operation = operations[i].toObject();
        const int before = document.undoStack().index();
        const RunResult result = registry.runEntry(document, clipId, operation);
        if (!result.ok)
            throw ExitError(kExitBadInput, text(QStringLiteral("operation %1 of %2 (%3): %4")
                                                    .arg(i + 1)
                                                    .arg(count)
                                                    .arg(TechniqueRegistry::entryLabel(operation), result.message)));
        applied.append(describe(document, clipId, operation, before, document.undoStack().index()));
    }

    writeMotion(document.clip(clipId)->motion, *out);

    if (args.flag("json")) {
        printJson(QJsonObject{
            {"input", source}, {"output", QString::fromStdString(*out)}, {"frames", frames}, {"operations", applied}});
        return kExitOk;
    }
    std::printf("applied %lld operation%s to %s (%d frames)\n", static_cast<long long>(count), count == 1 ? "" : "s",
                in.c_str(), frames);
    for (qsizetype i = 0; i < applied.size(); ++i) {
        const QJsonObject summary = applied[i].toObject();
        std::printf("  %lld %s: %s\n", static_cast<long long>(i + 1), text(summary["technique"].toString()).c_str(),
                    describeText(summary).c_str());
    }
    std::printf("wrote %s\n", out->c_str());
    return kExitOk;
}

int runPlugins(const CliArgs& args)
{
    args.expectPositionals(0, 0);
    const QStringList searchPath = TechniqueRegistry::defaultSearchPath();
    TechniqueRegistry registry;
    registry.loadPlugins(searchPath);

    if (args.flag("json")) {
        QJsonArray loaded, refused;
        for (const LoadedPlugin& plugin : registry.loaded()) {
            QJsonObject o = pluginJson(plugin.metadata);
            o["file"] = plugin.filePath;
            loaded.append(o);
        }
        for (const RefusedPlugin& plugin : registry.refused()) {
            QJsonObject o = pluginJson(plugin.metadata);
            o["file"] = plugin.filePath;
            o["reason"] = plugin.reason;
            refused.append(o);
        }
        printJson(QJsonObject{{"searchPath", QJsonArray::fromStringList(searchPath)},
                              {"builtIn", QJsonArray::fromStringList(registry.builtInTechniqueIds())},
                              {"loaded", loaded},
                              {"refused", refused}});
        return kExitOk;
    }
    std::printf("search path\n");
    if (searchPath.isEmpty())
        std::printf("  (no plugin folder exists)\n");
    for (const QString& folder : searchPath)
        std::printf("  %s\n", text(folder).c_str());
    // The shell's own edits (the timeline's bar drags, the limits editor)
    // are techniques scripts may name too.
    std::printf("built in: %s\n", text(registry.builtInTechniqueIds().join(QStringLiteral(", "))).c_str());
    std::printf("%zu loaded\n", registry.loaded().size());
    for (const LoadedPlugin& plugin : registry.loaded()) {
        const PluginMetadata& m = plugin.metadata;
        std::printf("  %-20s %-8s %s%s\n", text(m.id).c_str(), text(m.version).c_str(), text(m.name).c_str(),
                    m.category.isEmpty() ? "" : text(" (" + m.category + ")").c_str());
        if (!m.description.isEmpty())
            std::printf("  %-20s %s\n", "", text(m.description).c_str());
        std::printf("  %-20s %s\n", "", text(plugin.filePath).c_str());
    }
    std::printf("%zu refused\n", registry.refused().size());
    for (const RefusedPlugin& plugin : registry.refused()) {
        std::printf("  %s\n", text(plugin.filePath).c_str());
        std::printf("    %s\n", text(plugin.reason).c_str());
    }
    return kExitOk;
}

}  // namespace kinema::cli
