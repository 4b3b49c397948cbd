#include "posetreetechnique.h"

#include "intern/treeoperation.h"

#include <document/treecommands.h>
#include <formats/formaterror.h>
#include <formats/motionio.h>
#include <posetree/posetreefile.h>

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>

#include <cmath>

namespace kinema {

namespace intern {

namespace {

QString fromStd(const std::string& s)
{
    return QString::fromStdString(s);
}

QString cleanAbsolute(const QString& folder, const QString& path)
{
    return QDir::cleanPath(QDir(folder).absoluteFilePath(path));
}

}  // namespace

QString TreeOperation::folder() const
{
    if (!entry().filePath.isEmpty())
        return QFileInfo(entry().filePath).absolutePath();
    if (!m_document.fileName().isEmpty())
        return QFileInfo(m_document.fileName()).absolutePath();
    return QDir::currentPath();
}

PoseTreeNodeId TreeOperation::node(const QString& key, bool optional, bool readsOnly) const
{
    if (!ok())
        return kNoPoseTreeNode;
    const QJsonValue value = m_p.json().value(key);
    if (value.isUndefined()) {
        if (!optional)
            fail(tr("\"%1\" (a node id or name) is missing").arg(key));
        return kNoPoseTreeNode;
    }
    PoseTreeNodeId id = kNoPoseTreeNode;
    if (value.isDouble()) {
        const double v = value.toDouble();
        if (v != std::floor(v) || std::abs(v) > 2147483647.0 || !tree().node(static_cast<int>(v))) {
            fail(tr("\"%1\": the tree has no node %2").arg(key).arg(v));
            return kNoPoseTreeNode;
        }
        id = static_cast<PoseTreeNodeId>(v);
    } else if (value.isString()) {
        const std::string name = value.toString().toStdString();
        std::vector<PoseTreeNodeId> named;
        QStringList names;
        for (PoseTreeNodeId n : tree().nodeIds()) {
            names << fromStd(tree().node(n)->name);
            if (tree().node(n)->name == name)
                named.push_back(n);
        }
        if (named.empty()) {
            const QStringList close = ParameterReader::closeNames(names, value.toString());
            fail(close.isEmpty() ? tr("\"%1\": the tree has no node named \"%2\"").arg(key, value.toString())
                                 : tr("\"%1\": the tree has no node named \"%2\" (did you mean %3?)")
                                       .arg(key, value.toString(), close.join(QStringLiteral(", "))));
            return kNoPoseTreeNode;
        }
        if (named.size() > 1) {
            QStringList ids;
            for (PoseTreeNodeId n : named)
                ids << QString::number(n);
            fail(tr("\"%1\": %2 nodes are named \"%3\" (ids %4); name it by its id")
                     .arg(key)
                     .arg(named.size())
                     .arg(value.toString(), ids.join(QStringLiteral(", "))));
            return kNoPoseTreeNode;
        }
        id = named.front();
    } else {
        fail(tr("\"%1\" must be a node id (a number) or a node name (a string)").arg(key));
        return kNoPoseTreeNode;
    }
    if (!readsOnly && (key == QLatin1String("node") || key == QLatin1String("parent")) && refuseLocked(id))
        return kNoPoseTreeNode;
    m_p.record(key, id);
    return id;
}

bool TreeOperation::refuseLocked(PoseTreeNodeId node) const
{
    if (!ok() || !entry().refuseReadOnlyFiles || node == kNoPoseTreeNode)
        return !ok();
    const QString file = nodeFile(entry(), node);
    if (file.isEmpty() || !isReadOnlyFile(file))
        return false;
    fail(tr("node %1 (\"%2\") lives in %3, which cannot be written (a subtree someone else owns); its edits are "
            "refused")
             .arg(node)
             .arg(fromStd(tree().node(node)->name), QDir::toNativeSeparators(file)));
    return true;
}

int TreeOperation::target(const QString& key, PoseTreeNodeId node) const
{
    if (!ok())
        return -1;
    const int count = static_cast<int>(tree().node(node)->targets.size());
    if (count == 0) {
        fail(tr("\"%1\": node %2 has no targets").arg(key).arg(node));
        return -1;
    }
    return integer(key, std::nullopt, 0, count - 1);
}

int TreeOperation::integer(const QString& key, std::optional<int> fallback, int min, int max) const
{
    if (!ok())
        return fallback.value_or(min);
    const QJsonValue value = m_p.json().value(key);
    if (value.isUndefined()) {
        if (!fallback) {
            fail(tr("\"%1\" is missing").arg(key));
            return min;
        }
        m_p.record(key, *fallback);
        return *fallback;
    }
    double v = 0.0;
    if (!m_p.readNumber(value, ParameterReader::label(key), &v))
        return min;
    if (v != std::floor(v) || v < min || v > max) {
        fail(tr("\"%1\" must be a whole number from %2 to %3, not %4").arg(key).arg(min).arg(max).arg(v));
        return min;
    }
    m_p.record(key, static_cast<int>(v));
    return static_cast<int>(v);
}

Eigen::Vector3d TreeOperation::position(const QString& key, int dims) const
{
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    if (!ok())
        return at;
    const QJsonValue value = m_p.json().value(key);
    if (value.isUndefined()) {
        fail(tr("\"%1\" (a position) is missing").arg(key));
        return at;
    }
    const QJsonArray array = value.toArray();
    if (!value.isArray() || array.size() != dims) {
        fail(tr("\"%1\" must be an array of %2 numbers, this node's %2D position").arg(key).arg(dims));
        return at;
    }
    QJsonArray recorded;
    for (int d = 0; d < dims; ++d) {
        if (!m_p.readNumber(array[d], QStringLiteral("\"%1\"[%2]").arg(key).arg(d), &at[d]))
            return at;
        if (std::abs(at[d]) > PoseTreeFile::kMaxMagnitude) {
            fail(tr("\"%1\"[%2] %3 is beyond the %4 a pose tree's positions may reach")
                     .arg(key)
                     .arg(d)
                     .arg(at[d])
                     .arg(PoseTreeFile::kMaxMagnitude));
            return at;
        }
        recorded.append(at[d]);
    }
    m_p.record(key, recorded);
    return at;
}

QString TreeOperation::text(const QString& key, std::optional<QString> fallback) const
{
    if (!ok())
        return fallback.value_or(QString());
    const QJsonValue value = m_p.json().value(key);
    if (value.isUndefined()) {
        if (!fallback)
            fail(tr("\"%1\" is missing").arg(key));
        else
            m_p.record(key, *fallback);
        return fallback.value_or(QString());
    }
    if (!value.isString()) {
        fail(tr("\"%1\" must be a string").arg(key));
        return {};
    }
    m_p.record(key, value);
    return value.toString();
}

double TreeOperation::time(const QString& key) const
{
    double t = 0.0;
    if (!ok())
        return t;
    const QJsonValue value = m_p.json().value(key);
    if (value.isUndefined()) {
        fail(tr("\"%1\" (a time in seconds) is missing").arg(key));
        return t;
    }
    if (!m_p.readNumber(value, ParameterReader::label(key), &t))
        return 0.0;
    if (t < 0.0 || t > PoseTreeFile::kMaxMagnitude) {
        fail(tr("\"%1\" must be a time from 0 to %2 seconds, not %3").arg(key).arg(PoseTreeFile::kMaxMagnitude).arg(t));
        return 0.0;
    }
    m_p.record(key, t);
    return t;
}

TreeClipChoice TreeOperation::clip(const QString& key) const
{
    TreeClipChoice choice;
    if (!ok())
        return choice;
    const QJsonValue value = m_p.json().value(key);
    if (!value.isString() || value.toString().isEmpty()) {
        fail(value.isUndefined() ? tr("\"%1\" (a clip file) is missing").arg(key)
                                 : tr("\"%1\" must be the path of a clip file").arg(key));
        return choice;
    }
    const QString base = folder();
    const QString wanted = cleanAbsolute(base, value.toString());
    const auto& clips = tree().clips();
    for (size_t c = 0; c < clips.size(); ++c)
        if (cleanAbsolute(base, fromStd(clips[c].path)) == wanted) {
            choice.index = static_cast<int>(c);
            choice.path = wanted.toStdString();
            choice.motion = clips[c].motion;
            m_p.record(key, value);
            return choice;
        }
    const QFileInfo info(wanted);
    if (!info.exists()) {
        fail(tr("\"%1\": there is no clip file %2").arg(key, wanted));
        return choice;
    }
    if (!info.isFile()) {
        fail(tr("\"%1\": %2 is not a regular file (a pipe, a device or a folder)").arg(key, wanted));
        return choice;
    }
    try {
        choice.motion = std::make_shared<const Motion>(readMotion(wanted.toStdString()));
    } catch (const FormatError& e) {
        fail(tr("\"%1\": %2").arg(key, fromStd(e.what())));
        return choice;
    }
    choice.path = wanted.toStdString();
    m_p.record(key, value);
    return choice;
}

TreePoseChoice TreeOperation::pose(const QString& key) const
{
    TreePoseChoice choice;
    if (!ok())
        return choice;
    const QJsonValue value = m_p.json().value(key);
    if (!value.isObject()) {
        fail(value.isUndefined() ? tr("\"%1\" (a pose) is missing").arg(key)
                                 : tr("\"%1\" must be {\"clip\": PATH, \"frame\": F} or {\"rotations\": [...], "
                                      "\"translations\": [...]}")
                                       .arg(key));
        return choice;
    }
    const QJsonObject object = value.toObject();
    const Skeleton& skeleton = tree().skeleton();
    if (object.contains(QStringLiteral("clip"))) {
        ParameterReader inner(m_document, object, QString(), {QStringLiteral("clip"), QStringLiteral("frame")});
        if (!inner.ok()) {
            fail(tr("\"%1\": %2").arg(key, inner.error()));
            return choice;
        }
        const TreeOperation innerOp(m_document, m_tree, inner, 0);
        choice.clip = innerOp.clip(QStringLiteral("clip"));
        if (inner.ok())
            choice.frame =
                innerOp.integer(QStringLiteral("frame"), std::nullopt, 0, choice.clip.motion->frameCount() - 1);
        if (!inner.ok()) {
            fail(tr("\"%1\": %2").arg(key, inner.error()));
            return choice;
        }
        choice.pose = choice.clip.motion->pose(choice.frame);
        QJsonObject recorded = inner.operation();
        recorded.remove(QStringLiteral("technique"));
        m_p.record(key, recorded);
        return choice;
    }
    const QJsonArray rotations = object.value(QStringLiteral("rotations")).toArray();
    const QJsonArray translations = object.value(QStringLiteral("translations")).toArray();
    for (const QString& k : object.keys())
        if (k != QLatin1String("rotations") && k != QLatin1String("translations")) {
            fail(tr("\"%1\": unknown key \"%2\" (a pose is {\"clip\", \"frame\"} or {\"rotations\", "
                    "\"translations\"})")
                     .arg(key, k));
            return choice;
        }
    if (rotations.size() != skeleton.jointCount() || translations.size() != skeleton.translatedJointCount()) {
        fail(tr("\"%1\" must hold %2 rotations and %3 translations, this tree's joint layout, not %4 and %5")
                 .arg(key)
                 .arg(skeleton.jointCount())
                 .arg(skeleton.translatedJointCount())
                 .arg(rotations.size())
                 .arg(translations.size()));
        return choice;
    }
    auto readVector = [&](const QJsonValue& v, int size, const QString& label, double* out) {
        const QJsonArray a = v.toArray();
        if (!v.isArray() || a.size() != size)
            return fail(tr("%1 must be an array of %2 numbers").arg(label).arg(size));
        for (int i = 0; i < size; ++i) {
            if (!m_p.readNumber(a[i], QStringLiteral("%1[%2]").arg(label).arg(i), &out[i]))
                return false;
            if (std::abs(out[i]) > PoseTreeFile::kMaxMagnitude)
                return fail(tr("%1[%2] %3 is outside -%4 to %4")
                                .arg(label)
                                .arg(i)
                                .arg(out[i])
                                .arg(PoseTreeFile::kMaxMagnitude));
        }
        return true;
    };
    choice.pose.rotations.resize(static_cast<size_t>(skeleton.jointCount()));
    choice.pose.translations.resize(static_cast<size_t>(skeleton.translatedJointCount()));
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        double q[4];
        if (!readVector(rotations[j], 4, QStringLiteral("\"%1\".rotations[%2]").arg(key).arg(j), q))
            return choice;
        const Eigen::Quaterniond rotation(q[0], q[1], q[2], q[3]);
        if (!(rotation.norm() > 1e-6)) {
            fail(tr("\"%1\".rotations[%2] must have a length other than 0").arg(key).arg(j));
            return choice;
        }
        choice.pose.rotations[static_cast<size_t>(j)] = rotation.normalized();
    }
    for (int j = 0; j < skeleton.translatedJointCount(); ++j) {
        double t[3];
        if (!readVector(translations[j], 3, QStringLiteral("\"%1\".translations[%2]").arg(key).arg(j), t))
            return choice;
        choice.pose.translations[static_cast<size_t>(j)] = Eigen::Vector3d(t[0], t[1], t[2]);
    }
    m_p.record(key, value);
    return choice;
}

int TreeOperation::ensureClip(SpatialPoseTree& tree, const TreeClipChoice& choice, std::string* error)
{
    if (choice.index >= 0 || !choice.motion)
        return choice.index;
    int index = -1;
    *error = tree.addClip(PoseTreeClip{choice.path, choice.motion}, &index);
    return error->empty() ? index : -1;
}

std::unique_ptr<DocumentCommand> TreeOperation::edit(const QString& text,
                                                     const std::function<std::string(SpatialPoseTree&)>& edit) const
{
    if (!ok())
        return nullptr;
    std::string error;
    auto command = PoseTreeEditCommand::run(m_document, m_tree, text, edit, m_p.operation(), &error, m_dragId);
    if (!command)
        fail(fromStd(error));
    return command;
}

}  // namespace intern

QStringList PoseTreeTechnique::actions()
{
    QStringList names;
    for (const intern::TreeActionEntry& a : intern::treeActions())
        names << QString::fromLatin1(a.name);
    return names;
}

RunResult PoseTreeTechnique::run(Document& document, ClipId, const QJsonObject& parameters)
{
    const QJsonValue actionValue = parameters.value(QStringLiteral("action"));
    if (!actionValue.isString())
        return RunResult::failure(tr("\"action\" (one of %1) is missing").arg(actions().join(QStringLiteral(", "))));
    const QString action = actionValue.toString();
    const intern::TreeActionEntry* entry = nullptr;
    for (const intern::TreeActionEntry& a : intern::treeActions())
        if (action == QLatin1String(a.name))
            entry = &a;
    if (!entry) {
        const QStringList close = ParameterReader::closeNames(actions(), action, 1);
        return RunResult::failure(
            close.isEmpty()
                ? tr("unknown action \"%1\" (the actions: %2)").arg(action, actions().join(QStringLiteral(", ")))
                : tr("unknown action \"%1\" (did you mean %2?)").arg(action, close.front()));
    }
    QStringList known = entry->keys;
    known << QStringLiteral("action") << QStringLiteral("tree") << QStringLiteral("dragId");
    ParameterReader reader(document, parameters, techniqueId(), known);
    reader.record(QStringLiteral("action"), action);
    const quint64 dragId = reader.dragId();
    PoseTreeId tree = kNoPoseTree;
    const std::vector<PoseTreeId> trees = document.treeIds();
    const QJsonValue treeValue = parameters.value(QStringLiteral("tree"));
    if (!reader.ok()) {
    } else if (treeValue.isUndefined()) {
        if (trees.size() == 1)
            tree = trees.front();
        else
            reader.fail(
                trees.empty()
                    ? tr("the document holds no pose tree")
                    : tr("the document holds %1 pose trees; \"tree\" names one (by id or name)").arg(trees.size()));
    } else {
        for (PoseTreeId t : trees)
            if ((treeValue.isDouble() && treeValue.toDouble() == t) ||
                (treeValue.isString() && treeValue.toString() == document.tree(t)->name))
                tree = t;
        if (tree == kNoPoseTree)
            reader.fail(tr("\"tree\": the document has no pose tree %1").arg(treeValue.toVariant().toString()));
        // A script names the tree only when the document holds several.
        else if (trees.size() > 1)
            reader.record(QStringLiteral("tree"), tree);
    }
    if (!reader.ok())
        return RunResult::failure(reader.error());
    intern::TreeOperation op(document, tree, reader, dragId);
    op.setProgress(m_progress);
    std::unique_ptr<DocumentCommand> command = entry->run(op);
    if (!command)
        return RunResult::failure(reader.ok() ? tr("the edit changed nothing") : reader.error());
    document.undoStack().push(command.release());
    return RunResult::success();
}

}  // namespace kinema
