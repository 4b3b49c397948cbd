#include "projectfile.h"

#include "document.h"
#include "intern/cborfields.h"

#include <formats/formaterror.h>
#include <posetree/posetreefile.h>

#include <QCborArray>
#include <QCborStreamReader>
#include <QCborValue>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QtEndian>

#include <algorithm>
#include <cstring>
#include <map>
#include <memory>

namespace kinema {

using namespace intern;

namespace {

// Largest project file read: far above any capture (the 49,060-frame bench
// clip is ~50 MB), and it keeps a mistaken open of some huge file cheap.
constexpr qint64 kMaxFileBytes = qint64(4) << 30;

constexpr double kKeepNorm = 1e-9;       // |norm - 1| below this: stored as is
constexpr double kNormaliseNorm = 1e-3;  // below this: normalised; above: refused

// --- little-endian double arrays ---------------------------------------------

void appendDouble(QByteArray& out, double d)
{
    quint64 bits;
    std::memcpy(&bits, &d, sizeof bits);
    bits = qToLittleEndian(bits);
    out.append(reinterpret_cast<const char*>(&bits), sizeof bits);
}

double readDouble(const char* p)
{
    quint64 bits;
    std::memcpy(&bits, p, sizeof bits);
    bits = qFromLittleEndian(bits);
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
}

QCborArray vectorArray(const Eigen::Vector3d& v)
{
    return {v.x(), v.y(), v.z()};
}

Eigen::Vector3d readVector(const QCborValue& value, const QString& where)
{
    const QCborArray a = asArray(value, where);
    if (a.size() != 3)
        refuse(where, QCoreApplication::translate("kinema::ProjectFile", "expected three numbers"));
    return {asNumber(a[0], where), asNumber(a[1], where), asNumber(a[2], where)};
}

// Names from files are bytes (a BVH may hold Latin-1); they are written as
// text when they are UTF-8 and as bytes otherwise, so they come back exact.
QCborValue nameValue(const std::string& name)
{
    const QByteArray bytes = QByteArray::fromStdString(name);
    const QString text = QString::fromUtf8(bytes);
    if (text.toUtf8() == bytes)
        return text;
    return bytes;
}

std::string readName(const QCborValue& value, const QString& where)
{
    if (value.isByteArray())
        return value.toByteArray().toStdString();
    return asText(value, where).toUtf8().toStdString();
}

// --- writing -------------------------------------------------------------------

QCborMap skeletonToCbor(const Skeleton& skeleton)
{
    QCborArray joints;
    for (const Joint& j : skeleton.joints()) {
        QCborArray channels;
        for (Channel c : j.channels)
            channels.append(QString::fromLatin1(channelName(c)));
        joints.append(
            QCborMap{{QStringLiteral("name"), nameValue(j.name)},
                     {QStringLiteral("parent"), j.parent},
                     {QStringLiteral("offset"), vectorArray(j.offset)},
                     {QStringLiteral("channels"), channels},
                     {QStringLiteral("rotationOrder"), QString::fromLatin1(rotationOrderName(j.rotationOrder))}});
    }
    QCborArray endSites;
    for (const EndSite& e : skeleton.endSites())
        endSites.append(
            QCborMap{{QStringLiteral("parent"), e.parent}, {QStringLiteral("offset"), vectorArray(e.offset)}});
    QCborMap roles;
    for (int r = 0; r < kJointRoleCount; ++r) {
        const auto role = static_cast<JointRole>(r);
        if (skeleton.hasRole(role))
            roles.insert(QString::fromLatin1(jointRoleName(role)), skeleton.roleJoint(role));
    }
    return {
        {QStringLiteral("joints"), joints}, {QStringLiteral("endSites"), endSites}, {QStringLiteral("roles"), roles}};
}

QString targetKindName(KeyPoseTarget::Kind kind)
{
    switch (kind) {
    case KeyPoseTarget::Kind::Count:
        return QStringLiteral("count");
    case KeyPoseTarget::Kind::Ratio:
        return QStringLiteral("ratio");
    case KeyPoseTarget::Kind::Tolerance:
        return QStringLiteral("tolerance");
    }
    return QStringLiteral("ratio");
}

QCborMap keyPosesToCbor(const KeyPoseSet& set)
{
    QCborArray frames;
    for (int f : set.frames)
        frames.append(f);
    QCborArray bars;
    for (const auto& [frame, bar] : set.bars)
        bars.append(QCborArray{frame, bar.before, bar.after});
    return {{QStringLiteral("method"), QString::fromLatin1(KeyPoseExtractor::methodName(set.method))},
            {QStringLiteral("target"), QCborMap{{QStringLiteral("kind"), targetKindName(set.target.kind)},
                                                {QStringLiteral("value"), set.target.value}}},
            {QStringLiteral("frames"), frames},
            {QStringLiteral("bars"), bars}};
}

QCborArray limitsToCbor(const JointLimits& limits)
{
    QCborArray out;
    for (int j = 0; j < limits.jointCount(); ++j) {
        const JointLimit& l = limits.limit(j);
        QCborArray entry{l.enabled};
        for (const AngleRange& r : l.axes) {
            entry.append(r.min);
            entry.append(r.max);
        }
        out.append(entry);
    }
    return out;
}

// A motion's skeleton and frames, bit for bit (a clip's, or a tree's own copy).
QCborMap motionToCbor(const Motion& m)
{
    QByteArray rotations;
    rotations.reserve(static_cast<qsizetype>(m.rotations().size() * 4 * sizeof(double)));
    for (const Eigen::Quaterniond& q : m.rotations())
        for (int i = 0; i < 4; ++i)
            appendDouble(rotations, q.coeffs()[i]);  // x, y, z, w
    QByteArray translations;
    translations.reserve(static_cast<qsizetype>(m.translations().size() * 3 * sizeof(double)));
    for (const Eigen::Vector3d& t : m.translations())
        for (int i = 0; i < 3; ++i)
            appendDouble(translations, t[i]);
    return {{QStringLiteral("skeleton"), skeletonToCbor(m.skeleton())},
            {QStringLiteral("frameTime"), m.frameTime()},
            {QStringLiteral("frameCount"), m.frameCount()},
            {QStringLiteral("rotations"), rotations},
            {QStringLiteral("translations"), translations}};
}

QCborMap clipToCbor(const Clip& clip)
{
    QCborMap map = motionToCbor(clip.motion);
    map.insert(QStringLiteral("name"), clip.name);
    map.insert(QStringLiteral("sourcePath"), clip.sourcePath);
    map.insert(QStringLiteral("keyPoses"), keyPosesToCbor(clip.keyPoses));
    map.insert(QStringLiteral("limits"), limitsToCbor(clip.limits));
    map.insert(QStringLiteral("ground"), QCborMap{{QStringLiteral("upAxis"), clip.ground.upAxis},
                                                  {QStringLiteral("upSign"), clip.ground.upSign},
                                                  {QStringLiteral("floorHeight"), clip.ground.floorHeight}});
    return map;
}

// --- reading -------------------------------------------------------------------

QString at(const QString& where, const char* key)
{
    return joinWhere(where, key);
}

QString at(const QString& where, const char* key, qsizetype index)
{
    return QStringLiteral("%1[%2]").arg(joinWhere(where, key)).arg(index);
}

Skeleton readSkeleton(const QCborMap& map, const QString& where)
{
    Skeleton skeleton;
    const QCborArray joints = asArray(field(map, "joints", where), at(where, "joints"));
    for (qsizetype i = 0; i < joints.size(); ++i) {
        const QString w = at(where, "joints", i);
        const QCborMap j = asMap(joints[i], w);
        Joint joint;
        joint.name = readName(field(j, "name", w), at(w, "name"));
        // Parents come before their children (FK relies on it); -1 is a root.
        joint.parent = asInt(field(j, "parent", w), at(w, "parent"), -1, static_cast<int>(i) - 1);
        joint.offset = readVector(field(j, "offset", w), at(w, "offset"));
        const QCborArray channels = asArray(field(j, "channels", w), at(w, "channels"));
        if (channels.size() > 6)
            refuse(at(w, "channels"), ProjectFileText::tr("more than six channels"));
        for (qsizetype c = 0; c < channels.size(); ++c) {
            const auto channel = channelFromName(asText(channels[c], at(w, "channels", c)).toStdString());
            if (!channel)
                refuse(at(w, "channels", c), ProjectFileText::tr("unknown channel \"%1\"").arg(channels[c].toString()));
            joint.channels.push_back(*channel);
        }
        const QString order = asText(field(j, "rotationOrder", w), at(w, "rotationOrder"));
        const auto parsedOrder = rotationOrderFromName(order.toStdString());
        if (!parsedOrder)
            refuse(at(w, "rotationOrder"), ProjectFileText::tr("unknown rotation order \"%1\"").arg(order));
        skeleton.addJoint(joint);
        // The order follows from the channels; a file where it does not was
        // not written by Kinema, and its angles would be read in another order.
        if (skeleton.joint(static_cast<int>(i)).rotationOrder != *parsedOrder)
            refuse(at(w, "rotationOrder"), ProjectFileText::tr("%1 does not match the channels").arg(order));
    }
    const QCborArray endSites = asArray(field(map, "endSites", where), at(where, "endSites"));
    for (qsizetype i = 0; i < endSites.size(); ++i) {
        const QString w = at(where, "endSites", i);
        const QCborMap e = asMap(endSites[i], w);
        EndSite site;
        site.parent = asInt(field(e, "parent", w), at(w, "parent"), 0, skeleton.jointCount() - 1);
        site.offset = readVector(field(e, "offset", w), at(w, "offset"));
        skeleton.addEndSite(site);
    }
    const QCborMap roles = asMap(field(map, "roles", where), at(where, "roles"));
    for (auto it = roles.constBegin(); it != roles.constEnd(); ++it) {
        const QString name = asText(it.key(), at(where, "roles"));
        const auto role = jointRoleFromName(name.toStdString());
        const QString w = at(where, "roles") + QLatin1Char('.') + name;
        if (!role)
            refuse(w, ProjectFileText::tr("unknown joint role"));
        skeleton.setRoleJoint(*role, asInt(it.value(), w, 0, skeleton.jointCount() - 1));
    }
    return skeleton;
}

KeyPoseSet readKeyPoses(const QCborMap& map, const QString& where, int frameCount)
{
    KeyPoseSet set;
    const QString method = asText(field(map, "method", where), at(where, "method"));
    const auto parsedMethod = KeyPoseExtractor::methodFromName(method.toStdString());
    if (!parsedMethod)
        refuse(at(where, "method"), ProjectFileText::tr("unknown key pose method \"%1\"").arg(method));
    set.method = *parsedMethod;
    const QString tw = at(where, "target");
    const QCborMap target = asMap(field(map, "target", where), tw);
    const QString kind = asText(field(target, "kind", tw), at(tw, "kind"));
    if (kind == QLatin1String("count"))
        set.target.kind = KeyPoseTarget::Kind::Count;
    else if (kind == QLatin1String("ratio"))
        set.target.kind = KeyPoseTarget::Kind::Ratio;
    else if (kind == QLatin1String("tolerance"))
        set.target.kind = KeyPoseTarget::Kind::Tolerance;
    else
        refuse(at(tw, "kind"), ProjectFileText::tr("unknown key pose target \"%1\"").arg(kind));
    set.target.value = asNumber(field(target, "value", tw), at(tw, "value"));

    const QCborArray frames = asArray(field(map, "frames", where), at(where, "frames"));
    if (frames.size() > frameCount)
        refuse(at(where, "frames"), ProjectFileText::tr("more key frames than frames"));
    set.frames.reserve(static_cast<std::size_t>(frames.size()));
    for (qsizetype i = 0; i < frames.size(); ++i) {
        const int f = asInt(frames[i], at(where, "frames", i), 0, frameCount - 1);
        if (!set.frames.empty() && f <= set.frames.back())
            refuse(at(where, "frames", i), ProjectFileText::tr("key frames are not sorted and unique"));
        set.frames.push_back(f);
    }
    const QCborArray bars = asArray(field(map, "bars", where), at(where, "bars"));
    for (qsizetype i = 0; i < bars.size(); ++i) {
        const QString w = at(where, "bars", i);
        const QCborArray bar = asArray(bars[i], w);
        if (bar.size() != 3)
            refuse(w, ProjectFileText::tr("expected [frame, before, after]"));
        const int frame = asInt(bar[0], w, 0, std::max(frameCount - 1, 0));
        IntervalBar b{asNumber(bar[1], w), asNumber(bar[2], w)};
        if (!set.bars.emplace(frame, b).second)
            refuse(w, ProjectFileText::tr("a second interval bar for frame %1").arg(frame));
    }
    return set;
}

JointLimits readLimits(const QCborArray& array, const QString& where, int jointCount)
{
    // A clip made without limits has none at all; otherwise one per joint.
    if (array.isEmpty())
        return {};
    if (array.size() != jointCount)
        refuse(where, ProjectFileText::tr("%1 joint limits for %2 joints").arg(array.size()).arg(jointCount));
    JointLimits limits(jointCount);
    for (int j = 0; j < jointCount; ++j) {
        const QString w = QStringLiteral("%1[%2]").arg(where).arg(j);
        const QCborArray entry = asArray(array[j], w);
        if (entry.size() != 7)
            refuse(w, ProjectFileText::tr("expected [enabled, min x, max x, min y, max y, min z, max z]"));
        JointLimit limit;
        limit.enabled = asBool(entry[0], w);
        for (int a = 0; a < 3; ++a)
            limit.axes[a] = {asNumber(entry[1 + 2 * a], w), asNumber(entry[2 + 2 * a], w)};
        limits.setLimit(j, limit);
    }
    return limits;
}

Motion readMotionFields(const QCborMap& map, const QString& where)
{
    Skeleton skeleton =
        readSkeleton(asMap(field(map, "skeleton", where), at(where, "skeleton")), at(where, "skeleton"));
    const double frameTime = asNumber(field(map, "frameTime", where), at(where, "frameTime"));
    if (!(frameTime > 0.0))
        refuse(at(where, "frameTime"), ProjectFileText::tr("must be positive"));

    // The frame count is what the rotation bytes hold; the stored count must
    // agree, and nothing is allocated before the bytes are known to be there.
    const QByteArray rotations = asBytes(field(map, "rotations", where), at(where, "rotations"));
    const QByteArray translations = asBytes(field(map, "translations", where), at(where, "translations"));
    const qint64 claimed =
        asInteger(field(map, "frameCount", where), at(where, "frameCount"), 0, std::numeric_limits<int>::max());
    const qint64 joints = skeleton.jointCount();
    const qint64 translated = skeleton.translatedJointCount();
    const qint64 rotationFrameBytes = joints * 4 * qint64(sizeof(double));
    const qint64 translationFrameBytes = translated * 3 * qint64(sizeof(double));
    if (joints == 0 && claimed != 0)
        refuse(at(where, "frameCount"), ProjectFileText::tr("frames without joints"));
    if (claimed * rotationFrameBytes != rotations.size())
        refuse(at(where, "rotations"), ProjectFileText::tr("%1 bytes, but %2 frames of %3 joints need %4")
                                           .arg(rotations.size())
                                           .arg(claimed)
                                           .arg(joints)
                                           .arg(claimed * rotationFrameBytes));
    if (claimed * translationFrameBytes != translations.size())
        refuse(at(where, "translations"), ProjectFileText::tr("%1 bytes, but %2 frames of %3 translated joints need %4")
                                              .arg(translations.size())
                                              .arg(claimed)
                                              .arg(translated)
                                              .arg(claimed * translationFrameBytes));
    const int frameCount = static_cast<int>(claimed);
    Motion motion(std::move(skeleton), frameCount, frameTime);
    const char* r = rotations.constData();
    for (int f = 0; f < frameCount; ++f) {
        for (int j = 0; j < joints; ++j, r += 4 * sizeof(double)) {
            Eigen::Quaterniond q;
            for (int i = 0; i < 4; ++i)
                q.coeffs()[i] = readDouble(r + i * sizeof(double));
            const double norm = q.norm();
            if (!q.coeffs().allFinite() || !(std::abs(norm - 1.0) <= kNormaliseNorm))
                refuse(at(where, "rotations"),
                       ProjectFileText::tr("frame %1, joint %2: not a unit quaternion (length %3)")
                           .arg(f)
                           .arg(j)
                           .arg(norm));
            if (std::abs(norm - 1.0) > kKeepNorm)
                q.normalize();
            motion.rotation(f, j) = q;
        }
    }
    const char* t = translations.constData();
    for (std::size_t i = 0; i < motion.translations().size(); ++i, t += 3 * sizeof(double)) {
        Eigen::Vector3d v(readDouble(t), readDouble(t + sizeof(double)), readDouble(t + 2 * sizeof(double)));
        if (!v.allFinite())
            refuse(at(where, "translations"),
                   ProjectFileText::tr("frame %1: not a finite translation").arg(i / translated));
        motion.translations()[i] = v;
    }
    return motion;
}

Clip readClip(const QCborMap& map, const QString& where)
{
    Clip clip;
    clip.name = asText(field(map, "name", where), at(where, "name"));
    clip.sourcePath = asText(field(map, "sourcePath", where), at(where, "sourcePath"));
    Motion motion = readMotionFields(map, where);
    const int frameCount = motion.frameCount();
    clip.keyPoses =
        readKeyPoses(asMap(field(map, "keyPoses", where), at(where, "keyPoses")), at(where, "keyPoses"), frameCount);
    clip.limits =
        readLimits(asArray(field(map, "limits", where), at(where, "limits")), at(where, "limits"), motion.jointCount());
    const QString gw = at(where, "ground");
    const QCborMap ground = asMap(field(map, "ground", where), gw);
    clip.ground.upAxis = asInt(field(ground, "upAxis", gw), at(gw, "upAxis"), 0, 2);
    clip.ground.upSign = asNumber(field(ground, "upSign", gw), at(gw, "upSign"));
    if (clip.ground.upSign != 1.0 && clip.ground.upSign != -1.0)
        refuse(at(gw, "upSign"), ProjectFileText::tr("must be 1 or -1"));
    clip.ground.floorHeight = asNumber(field(ground, "floorHeight", gw), at(gw, "floorHeight"));
    clip.motion = std::move(motion);
    return clip;
}

// --- pose trees ----------------------------------------------------------------
//
// A tree is kept as the files it would write (PoseTreeFile::stage: the same
// texts, the same checks, read back before they are kept), staged at its own
// file or, for a tree not yet saved, at a stand-in path under a folder no
// file is read from. Its clips are the tree's own copies (a target names a
// frame of the clip as the tree holds it): each one is a clip of the project
// when the motions agree bit for bit, else stored beside the texts.

const QString kUnsavedTreeFolder = QStringLiteral("/kinema-project-tree");

bool sameMotion(const Motion& a, const Motion& b)
{
    return a.frameCount() == b.frameCount() && a.jointCount() == b.jointCount() && a.frameTime() == b.frameTime() &&
           a.rotations().size() == b.rotations().size() && a.translations() == b.translations() &&
           std::equal(
               a.rotations().begin(), a.rotations().end(), b.rotations().begin(),
               [](const Eigen::Quaterniond& p, const Eigen::Quaterniond& q) { return p.coeffs() == q.coeffs(); });
}

QCborArray treesToCbor(const Document& document, const std::vector<const Clip*>& clips)
{
    QCborArray trees;
    const std::vector<PoseTreeId> ids = document.treeIds();
    for (size_t t = 0; t < ids.size(); ++t) {
        const DocumentTree& tree = *document.tree(ids[t]);
        const QString root = tree.filePath.isEmpty()
                                 ? QStringLiteral("%1/%2.kptree.json").arg(kUnsavedTreeFolder).arg(t)
                                 : tree.filePath;
        // A tree the writer refuses cannot be in a project either; save()
        // wrote its files first and said so.
        PoseTreeFile::Staged staged;
        try {
            PoseTreeFile::WriteOptions options;
            options.clipBase = QFileInfo(root).absolutePath().toStdString();
            staged = PoseTreeFile::stage(tree.tree, root.toStdString(), options);
        } catch (const FormatError&) {
            continue;
        }
        QCborArray files;
        for (const auto& [path, text] : staged.files)
            files.append(QCborArray{QString::fromStdString(path), QByteArray::fromStdString(text)});
        QCborArray treeClips;
        for (size_t c = 0; c < staged.clipPaths.size(); ++c) {
            const Motion& motion = *tree.tree.clips()[c].motion;
            QCborMap entry{{QStringLiteral("path"), QString::fromStdString(staged.clipPaths[c])}};
            const auto same = std::find_if(clips.begin(), clips.end(),
                                           [&](const Clip* clip) { return clip && sameMotion(clip->motion, motion); });
            if (same != clips.end())
                entry.insert(QStringLiteral("clip"), static_cast<qint64>(same - clips.begin()));
            else
                entry.insert(QStringLiteral("motion"), motionToCbor(motion));
            treeClips.append(entry);
        }
        trees.append(QCborMap{{QStringLiteral("name"), tree.name},
                              {QStringLiteral("file"), tree.filePath},
                              {QStringLiteral("root"), root},
                              {QStringLiteral("refuseReadOnlyFiles"), tree.refuseReadOnlyFiles},
                              {QStringLiteral("skeleton"), skeletonToCbor(tree.tree.skeleton())},
                              {QStringLiteral("files"), files},
                              {QStringLiteral("clips"), treeClips}});
    }
    return trees;
}

std::vector<DocumentTree> readTrees(const QCborArray& array, const std::vector<Clip>& clips)
{
    std::vector<DocumentTree> trees;
    for (qsizetype i = 0; i < array.size(); ++i) {
        const QString where = at({}, "trees", i);
        const QCborMap map = asMap(array[i], where);
        DocumentTree tree;
        tree.name = asText(field(map, "name", where), at(where, "name"));
        tree.filePath = asText(field(map, "file", where), at(where, "file"));
        tree.refuseReadOnlyFiles = asBool(field(map, "refuseReadOnlyFiles", where), at(where, "refuseReadOnlyFiles"));
        const QString root = asText(field(map, "root", where), at(where, "root"));
        std::map<std::string, std::string> files;
        const QCborArray fileArray = asArray(field(map, "files", where), at(where, "files"));
        for (qsizetype f = 0; f < fileArray.size(); ++f) {
            const QString fw = at(where, "files", f);
            const QCborArray entry = asArray(fileArray[f], fw);
            if (entry.size() != 2 || !entry[0].isString() || !entry[1].isByteArray())
                refuse(fw, ProjectFileText::tr("expected [path, text]"));
            files[entry[0].toString().toStdString()] = entry[1].toByteArray().toStdString();
        }
        std::map<std::string, std::shared_ptr<const Motion>> motions;
        const QCborArray clipArray = asArray(field(map, "clips", where), at(where, "clips"));
        for (qsizetype c = 0; c < clipArray.size(); ++c) {
            const QString cw = at(where, "clips", c);
            const QCborMap entry = asMap(clipArray[c], cw);
            const std::string path = asText(field(entry, "path", cw), at(cw, "path")).toStdString();
            if (entry.contains(QStringLiteral("clip"))) {
                const qint64 index = asInteger(entry.value(QStringLiteral("clip")), at(cw, "clip"), 0,
                                               static_cast<qint64>(clips.size()) - 1);
                motions[path] = std::make_shared<const Motion>(clips[static_cast<size_t>(index)].motion);
            } else {
                motions[path] = std::make_shared<const Motion>(
                    readMotionFields(asMap(field(entry, "motion", cw), at(cw, "motion")), at(cw, "motion")));
            }
        }
        PoseTreeFile::ReadOptions options;
        options.skeleton = readSkeleton(asMap(field(map, "skeleton", where), at(where, "skeleton")), at(where, "skeleton"));
        // Only what the project holds: reading a project never opens other files.
        options.loadClip = [&motions](const std::string& path) -> std::shared_ptr<const Motion> {
            const auto found = motions.find(path);
            if (found == motions.end())
                throw FormatError(FormatError::Kind::BadInput, path, 0, "this clip is not in the project");
            return found->second;
        };
        try {
            tree.tree = PoseTreeFile::readStaged(files, root.toStdString(), options);
        } catch (const FormatError& e) {
            refuse(where, QString::fromStdString(e.what()));
        }
        trees.push_back(std::move(tree));
    }
    return trees;
}

QString displayName(const QString& fileName)
{
    return fileName.isEmpty() ? ProjectFileText::tr("the project") : fileName;
}

void setError(QString* error, const QString& message)
{
    if (error)
        *error = message;
}

}  // namespace

QCborMap ProjectFile::toCbor(const std::vector<const Clip*>& clips, const QCborMap& viewState)
{
    QCborArray array;
    for (const Clip* clip : clips)
        if (clip)
            array.append(clipToCbor(*clip));
    return {{QStringLiteral("format"), QLatin1String(kFormatMarker)},
            {QStringLiteral("version"), kVersion},
            {QStringLiteral("clips"), array},
            {QStringLiteral("viewState"), viewState}};
}

QCborMap ProjectFile::toCbor(const Document& document)
{
    std::vector<const Clip*> clips;
    for (ClipId id : document.clipIds())
        clips.push_back(document.clip(id));
    QCborMap map = toCbor(clips, document.viewState());
    if (!document.treeIds().empty())
        map.insert(QStringLiteral("trees"), treesToCbor(document, clips));
    return map;
}

QByteArray ProjectFile::encode(const Document& document)
{
    return QCborValue(toCbor(document)).toCbor();
}

bool ProjectFile::writeFile(const QString& path, const QByteArray& data, QString* error)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        setError(error, ProjectFileText::tr("Could not write %1: %2").arg(path, file.errorString()));
        return false;
    }
    if (file.write(data) != data.size()) {
        setError(error, ProjectFileText::tr("Could not write %1: %2").arg(path, file.errorString()));
        file.cancelWriting();
        return false;
    }
    if (!file.commit()) {
        setError(error, ProjectFileText::tr("Could not write %1: %2").arg(path, file.errorString()));
        return false;
    }
    return true;
}

bool ProjectFile::save(const Document& document, const QString& path, QString* error)
{
    return writeFile(path, encode(document), error);
}

bool ProjectFile::decode(const QByteArray& data, const QString& fileName, std::vector<Clip>* clips, QCborMap* viewState,
                         QString* error)
{
    return decode(data, fileName, clips, nullptr, viewState, error);
}

bool ProjectFile::decode(const QByteArray& data, const QString& fileName, std::vector<Clip>* clips,
                         std::vector<DocumentTree>* trees, QCborMap* viewState, QString* error)
{
    if (clips)
        clips->clear();
    if (trees)
        trees->clear();
    if (viewState)
        *viewState = {};
    const QString name = displayName(fileName);
    QCborStreamReader reader(data);
    const QCborValue root = QCborValue::fromCbor(reader);
    if (reader.lastError() != QCborError::NoError) {
        setError(error, ProjectFileText::tr("%1 is not a Kinema project or is damaged: %2 (at byte %3)")
                            .arg(name, reader.lastError().toString())
                            .arg(reader.currentOffset()));
        return false;
    }
    // fromCbor stops after one item; anything behind it means the file is
    // not what was written.
    if (reader.currentOffset() != data.size()) {
        setError(
            error,
            ProjectFileText::tr("%1 is damaged: unexpected data after byte %2.").arg(name).arg(reader.currentOffset()));
        return false;
    }
    if (!root.isMap() || root.toMap().value(QStringLiteral("format")).toString() != QLatin1String(kFormatMarker)) {
        setError(error, ProjectFileText::tr("%1 is not a Kinema project.").arg(name));
        return false;
    }
    const QCborMap top = root.toMap();
    const QCborValue version = top.value(QStringLiteral("version"));
    if (!version.isInteger() || version.toInteger() < 1) {
        setError(error, ProjectFileText::tr("%1 is damaged: its format version is missing or invalid.").arg(name));
        return false;
    }
    if (version.toInteger() > kVersion) {
        setError(error,
                 ProjectFileText::tr("%1 was written by a newer Kinema (project format version %2); this version reads "
                                     "version %3 and older.")
                     .arg(name)
                     .arg(version.toInteger())
                     .arg(kVersion));
        return false;
    }
    std::vector<Clip> loaded;
    std::vector<DocumentTree> loadedTrees;
    QCborMap state;
    try {
        const QCborArray array = asArray(field(top, "clips", {}), QStringLiteral("clips"));
        for (qsizetype i = 0; i < array.size(); ++i) {
            const QString where = at({}, "clips", i);
            loaded.push_back(readClip(asMap(array[i], where), where));
        }
        const QCborValue v = top.value(QStringLiteral("viewState"));
        if (!v.isUndefined())
            state = asMap(v, QStringLiteral("viewState"));
        const QCborValue t = top.value(QStringLiteral("trees"));
        if (!t.isUndefined())
            loadedTrees = readTrees(asArray(t, QStringLiteral("trees")), loaded);
    } catch (const Refusal& refusal) {
        setError(error, ProjectFileText::tr("%1 is damaged: %2: %3").arg(name, refusal.where, refusal.what));
        return false;
    }
    if (clips)
        *clips = std::move(loaded);
    if (trees)
        *trees = std::move(loadedTrees);
    if (viewState)
        *viewState = state;
    return true;
}

bool ProjectFile::load(const QString& path, std::vector<Clip>* clips, QCborMap* viewState, QString* error)
{
    return load(path, clips, nullptr, viewState, error);
}

bool ProjectFile::load(const QString& path, std::vector<Clip>* clips, std::vector<DocumentTree>* trees,
                       QCborMap* viewState, QString* error)
{
    if (clips)
        clips->clear();
    if (trees)
        trees->clear();
    if (viewState)
        *viewState = {};
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        setError(error, ProjectFileText::tr("Could not open %1: %2").arg(path, file.errorString()));
        return false;
    }
    if (file.size() > kMaxFileBytes) {
        setError(error, ProjectFileText::tr("%1 is too large to be a Kinema project.").arg(path));
        return false;
    }
    const QByteArray data = file.readAll();
    if (file.error() != QFileDevice::NoError) {
        setError(error, ProjectFileText::tr("Could not read %1: %2").arg(path, file.errorString()));
        return false;
    }
    return decode(data, path, clips, trees, viewState, error);
}

}  // namespace kinema
