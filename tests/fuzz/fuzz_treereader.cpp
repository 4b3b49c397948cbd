// libFuzzer target for the pose tree reader (PoseTreeFile::read), also linked
// into the ctest replay of tests/fuzz/tree/seeds and tests/fuzz/tree/regressions
// (replay.cpp).
//
// Contract under test: any input either reads or is refused with a
// FormatError that says something; nothing else escapes, nothing crashes or
// hangs. A tree that read has only finite numbers within the files' bound.
// It writes (the only refusals allowed are those that depend on the folder
// written to: a subtree path out of it, or two subtrees in one file, which a
// read does not forbid), and what was written reads back with the same
// nodes, targets and branches.
//
// The input is the root file of a folder (posetree/) holding copies of
// tests/data/posetree, so its subtree references find files, beside a
// folder (mocap/) with a stand-in for each clip of tests/data/mocap; the
// clips themselves come from memory, read once.
#include <formats/bvhreader.h>
#include <posetree/posetreefile.h>

#include <testpaths.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>

namespace {

using namespace kinema;

[[noreturn]] void bug(const std::string& what)
{
    std::fprintf(stderr, "fuzz_treereader: %s\n", what.c_str());
    std::abort();
}

struct Fixture {
    // On tmpfs where there is one: a successful write syncs each file.
    QTemporaryDir root{QFileInfo("/dev/shm").isDir() ? "/dev/shm/kinema-fuzz-tree-XXXXXX"
                                                     : QDir::tempPath() + "/kinema-fuzz-tree-XXXXXX"};
    QString trees, output;
    std::string input;
    std::map<std::string, std::shared_ptr<const Motion>> clips;  // by file name, read on first use
    PoseTreeFile::ReadOptions options;

    Fixture()
    {
        if (!root.isValid())
            bug("no temporary folder");
        const QDir data(QString::fromStdString(test::dataDir()));
        trees = root.filePath("posetree");
        output = root.filePath("out");
        QDir().mkpath(trees);
        QDir().mkpath(root.filePath("mocap"));
        for (const QString& name : QDir(data.filePath("posetree")).entryList({"*.kptree.json"}, QDir::Files))
            QFile::copy(data.filePath("posetree/" + name), trees + "/" + name);
        for (const QString& name : QDir(data.filePath("mocap")).entryList({"*.bvh"}, QDir::Files)) {
            // Not empty: the reader refuses an empty clip file before any
            // loader sees it.
            QFile stand(root.filePath("mocap/" + name));
            if (stand.open(QIODevice::WriteOnly))
                stand.write("stand-in");
        }
        input = (trees + "/input.kptree.json").toStdString();
        options.loadClip = [this, data](const std::string& path) {
            const std::string name = QFileInfo(QString::fromStdString(path)).fileName().toStdString();
            auto& clip = clips[name];
            if (!clip) {
                const QString real = data.filePath("mocap/" + QString::fromStdString(name));
                if (!QFileInfo(real).isFile())
                    throw FormatError(FormatError::Kind::Io, path, 0, "not a clip of the fuzz fixture");
                clip = std::make_shared<const Motion>(BvhReader::readFile(real.toStdString()));
            }
            return clip;
        };
    }
};

Fixture& fixture()
{
    static Fixture f;
    return f;
}

void checkNumbers(const SpatialPoseTree& tree)
{
    auto bounded = [](double v) { return std::isfinite(v) && std::abs(v) <= PoseTreeFile::kMaxMagnitude; };
    if (!(tree.frameTime() > 0.0) || !bounded(tree.frameTime()))
        bug("the frame time is not a positive bounded number");
    for (PoseTreeNodeId id : tree.nodeIds()) {
        const PoseTreeNode& node = *tree.node(id);
        for (const PoseTarget& t : node.targets)
            if (!bounded(t.at.x()) || !bounded(t.at.y()) || !bounded(t.at.z()))
                bug("a target position is beyond the bound");
        for (double t : node.cursor.times())
            if (!bounded(t))
                bug("a cursor time is beyond the bound");
    }
}

// What the writer may refuse of a tree that read: it depends on where the
// copy goes, not on the tree.
bool refusedForThePlace(const FormatError& error)
{
    const std::string& why = error.reason();
    return why.find("outside the folder of the tree file") != std::string::npos ||
           why.find("two parts of the tree would be written") != std::string::npos ||
           why.find("another file of the tree") != std::string::npos;
}

void compare(const SpatialPoseTree& a, const SpatialPoseTree& b)
{
    const std::vector<PoseTreeNodeId> ia = a.nodeIds(), ib = b.nodeIds();
    if (ia.size() != ib.size())
        bug("the tree read back has another number of nodes");
    for (size_t n = 0; n < ia.size(); ++n) {
        const PoseTreeNode& x = *a.node(ia[n]);
        const PoseTreeNode& y = *b.node(ib[n]);
        if (x.targets.size() != y.targets.size() || x.branches.size() != y.branches.size() || x.dims != y.dims ||
            x.cursor.keyCount() != y.cursor.keyCount())
            bug("a node read back differs");
        for (size_t t = 0; t < x.targets.size(); ++t)
            if (x.targets[t].at != y.targets[t].at)
                bug("a target position read back differs");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    Fixture& f = fixture();
    {
        QFile file(QString::fromStdString(f.input));
        if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
            file.write(reinterpret_cast<const char*>(data), static_cast<qint64>(size)) != static_cast<qint64>(size))
            bug("cannot write the input");
    }
    SpatialPoseTree tree;
    try {
        tree = PoseTreeFile::read(f.input, f.options);
    } catch (const FormatError& refused) {
        if (std::getenv("KINEMA_FUZZ_VERBOSE"))
            std::fprintf(stderr, "%s\n", refused.what());
        if (refused.reason().empty())
            bug("a refusal without a message");
        return 0;
    }
    checkNumbers(tree);

    QDir(f.output).removeRecursively();
    QDir().mkpath(f.output);
    const std::string copy = (f.output + "/tree.kptree.json").toStdString();
    PoseTreeFile::WriteOptions options;
    options.clipBase = f.trees.toStdString();
    try {
        PoseTreeFile::write(tree, copy, options);
    } catch (const FormatError& refused) {
        if (std::getenv("KINEMA_FUZZ_VERBOSE"))
            std::fprintf(stderr, "not written: %s\n", refused.what());
        if (!refusedForThePlace(refused))
            bug(std::string("a tree that read was refused by the writer: ") + refused.what());
        return 0;
    }
    try {
        compare(tree, PoseTreeFile::read(copy, f.options));
    } catch (const FormatError& refused) {
        bug(std::string("the written tree does not read back: ") + refused.what());
    }
    return 0;
}
