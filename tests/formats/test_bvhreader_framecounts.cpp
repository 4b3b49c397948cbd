// Frames: against the frame lines a file holds, on copies of shipped clips
// cut or edited at test time: a truncated file is refused with the count of
// its complete frames, or read up to them when allowed; a header that
// undercounts is read whole with a warning; text after the frames is refused.

#include <formats/bvhreader.h>
#include <formats/motionio.h>

#include "testdata.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cstring>

using namespace kinema;

namespace {

// A shipped clip's text split where its frame lines start, so copies can be
// cut and their header rewritten.
struct ClipText {
    std::string head;                // through the Frame Time: line
    std::vector<std::string> lines;  // the frame lines, each with its line break
    int framesLine = 0;              // 1-based line of Frames:
    int firstFrameLine = 0;          // 1-based line of frame 0

    explicit ClipText(const char* clip)
    {
        QFile file(QString::fromStdString(test::mocapPath(clip)));
        const std::string text = file.open(QIODevice::ReadOnly) ? file.readAll().toStdString() : std::string();
        const size_t frameTime = text.find("Frame Time:");
        const size_t dataStart = text.find('\n', frameTime) + 1;
        head = text.substr(0, dataStart);
        framesLine = 1 + int(std::count(text.begin(), text.begin() + text.find("Frames:"), '\n'));
        firstFrameLine = 1 + int(std::count(head.begin(), head.end(), '\n'));
        for (size_t p = dataStart; p < text.size();) {
            const size_t end = std::min(text.find('\n', p), text.size() - 1) + 1;
            lines.push_back(text.substr(p, end - p));
            p = end;
        }
    }

    // The head with its Frames: count replaced.
    std::string headSaying(int64_t frames) const
    {
        const size_t at = head.find("Frames:");
        const size_t end = head.find_first_of("\r\n", at);
        return head.substr(0, at) + "Frames: " + std::to_string(frames) + head.substr(end);
    }

    // The first `complete` frame lines, then the first `values` values of the
    // next line (none: the file ends at a line break).
    std::string cut(int complete, int values) const
    {
        std::string text = head;
        for (int f = 0; f < complete; ++f)
            text += lines[size_t(f)];
        if (values > 0) {
            const std::string& next = lines[size_t(complete)];
            size_t p = 0;
            for (int v = 0; v < values; ++v) {
                p = next.find_first_not_of(" \t", p);
                p = next.find_first_of(" \t\r\n", p);
            }
            text += next.substr(0, p);
        }
        return text;
    }

    std::string whole(int64_t declared) const
    {
        std::string text = headSaying(declared);
        for (const std::string& line : lines)
            text += line;
        return text;
    }
};

// The copy goes through a real file, as users' files do (the mapped reader).
std::string writeCopy(const QTemporaryDir& folder, const std::string& text, const char* name = "copy.bvh")
{
    const QString path = folder.filePath(QString::fromLatin1(name));
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(text.data(), qint64(text.size())) != qint64(text.size()))
        return {};
    return path.toStdString();
}

// True when `part` holds exactly the first part.frameCount() frames of `full`, bit for bit.
bool isPrefixOf(const Motion& part, const Motion& full)
{
    const size_t rotations = size_t(part.frameCount()) * size_t(part.jointCount());
    const size_t translations = size_t(part.frameCount()) * size_t(part.skeleton().translatedJointCount());
    return part.jointCount() == full.jointCount() && part.frameCount() <= full.frameCount() &&
           part.rotations().size() == rotations && part.translations().size() == translations &&
           std::memcmp(part.rotations().data(), full.rotations().data(), rotations * sizeof(Eigen::Quaterniond)) == 0 &&
           std::memcmp(part.translations().data(), full.translations().data(),
                       translations * sizeof(Eigen::Vector3d)) == 0;
}

}  // namespace

class TestBvhReaderFrameCounts : public QObject {
    Q_OBJECT

private slots:
    void truncatedIsRefusedWithTheCompleteCount_data();
    void truncatedIsRefusedWithTheCompleteCount();
    void allowTruncatedReadsExactlyTheCompleteFrames_data();
    void allowTruncatedReadsExactlyTheCompleteFrames();
    void undercountReadsEveryLineWithAWarning_data();
    void undercountReadsEveryLineWithAWarning();
    void partialLineAfterTheDeclaredFramesIsDropped();
    void textAfterTheFramesIsRefused();
    void absurdHeaderAllocatesByTheLines();
    void readMotionPassesTheOptions();

private:
    static void addCuts();
};

void TestBvhReaderFrameCounts::addCuts()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<int>("complete");
    QTest::addColumn<int>("partialValues");
    // Values of the partial last line: 0 means the cut fell on a line break.
    QTest::newRow("walk, mid-line") << "walk_cmu_05_01.bvh" << 208 << 50;
    QTest::newRow("walk, at a line break") << "walk_cmu_05_01.bvh" << 208 << 0;
    QTest::newRow("walk, after one value") << "walk_cmu_05_01.bvh" << 1 << 1;
    QTest::newRow("iclone punch, mid-line") << "punch_cmu_02_05_iclone.bvh" << 400 << 151;
    // 3.7 MB: its frames are parsed in chunks on several threads.
    QTest::newRow("long basketball, mid-line") << "long_basketball_cmu_06_13.bvh" << 4000 << 95;
}

void TestBvhReaderFrameCounts::truncatedIsRefusedWithTheCompleteCount_data()
{
    addCuts();
}

void TestBvhReaderFrameCounts::truncatedIsRefusedWithTheCompleteCount()
{
    QFETCH(QString, clip);
    QFETCH(int, complete);
    QFETCH(int, partialValues);
    const ClipText text(clip.toUtf8().constData());
    const int declared = int(text.lines.size());
    QTemporaryDir folder;
    const std::string path = writeCopy(folder, text.cut(complete, partialValues));
    QVERIFY(!path.empty());
    try {
        BvhReader::readFile(path);
        QFAIL("a truncated file was read");
    } catch (const FormatError& e) {
        QCOMPARE(e.kind(), FormatError::Kind::BadInput);
        QVERIFY(e.truncation());
        QCOMPARE(e.truncation()->completeFrames, complete);
        QCOMPARE(e.truncation()->declaredFrames, int64_t(declared));
        const std::string expected = "the file ends after " + std::to_string(complete) + " of the " +
                                     std::to_string(declared) + " frames that Frames: on line " +
                                     std::to_string(text.framesLine) + " declares";
        QVERIFY2(e.reason().find(expected) == 0, e.what());
        // The line of the partial frame, or the line after the last frame.
        QCOMPARE(e.line(), text.firstFrameLine + complete);
        if (partialValues > 0)
            QVERIFY2(e.reason().find("partial frame (" + std::to_string(partialValues) + " of ") != std::string::npos,
                     e.what());
    }
}

void TestBvhReaderFrameCounts::allowTruncatedReadsExactlyTheCompleteFrames_data()
{
    addCuts();
}

void TestBvhReaderFrameCounts::allowTruncatedReadsExactlyTheCompleteFrames()
{
    QFETCH(QString, clip);
    QFETCH(int, complete);
    QFETCH(int, partialValues);
    const ClipText text(clip.toUtf8().constData());
    const Motion full = test::loadClip(clip);
    QTemporaryDir folder;
    const std::string path = writeCopy(folder, text.cut(complete, partialValues));
    std::vector<FormatWarning> warnings;
    BvhReader::Options options;
    options.allowTruncated = true;
    options.warnings = &warnings;
    const Motion part = BvhReader::readFile(path, options);
    QCOMPARE(part.frameCount(), complete);
    QVERIFY(isPrefixOf(part, full));
    QCOMPARE(part.frameTime(), full.frameTime());
    QCOMPARE(warnings.size(), size_t(1));
    QCOMPARE(warnings[0].file, path);
    QCOMPARE(warnings[0].line, text.firstFrameLine + complete);
    const std::string kept = "the " + std::to_string(complete) + " complete frame";
    QVERIFY2(warnings[0].reason.find(kept) != std::string::npos, warnings[0].reason.c_str());
}

void TestBvhReaderFrameCounts::undercountReadsEveryLineWithAWarning_data()
{
    QTest::addColumn<QString>("clip");
    QTest::addColumn<int>("missing");  // frames the header leaves out
    QTest::newRow("walk, by one") << "walk_cmu_05_01.bvh" << 1;
    QTest::newRow("walk, by many") << "walk_cmu_05_01.bvh" << 400;
    QTest::newRow("walk, header of 0") << "walk_cmu_05_01.bvh" << 599;
    QTest::newRow("3dsmax, by one") << "walk_cmu_131_01_3dsmax.bvh" << 1;
    QTest::newRow("long basketball, by many") << "long_basketball_cmu_06_13.bvh" << 3000;
}

void TestBvhReaderFrameCounts::undercountReadsEveryLineWithAWarning()
{
    QFETCH(QString, clip);
    QFETCH(int, missing);
    const ClipText text(clip.toUtf8().constData());
    const Motion full = test::loadClip(clip);
    QCOMPARE(int(text.lines.size()), full.frameCount());
    const int declared = full.frameCount() - missing;
    QTemporaryDir folder;
    const std::string path = writeCopy(folder, text.whole(declared));
    std::vector<FormatWarning> warnings;
    BvhReader::Options options;
    options.warnings = &warnings;
    const Motion motion = BvhReader::readFile(path, options);
    QCOMPARE(motion.frameCount(), full.frameCount());
    QVERIFY(isPrefixOf(motion, full));
    QCOMPARE(warnings.size(), size_t(1));
    QCOMPARE(warnings[0].line, text.framesLine);
    const std::string expected = "Frames: on line " + std::to_string(text.framesLine) + " says " +
                                 std::to_string(declared) + ", but the file holds " +
                                 std::to_string(full.frameCount()) + " complete frame lines";
    QVERIFY2(warnings[0].reason.find(expected) == 0, warnings[0].reason.c_str());
    QVERIFY(warnings[0].text().find(path + ":" + std::to_string(text.framesLine) + ": ") == 0);

    // Without a place for warnings the file reads the same.
    QVERIFY(isPrefixOf(BvhReader::readFile(path), motion));
}

void TestBvhReaderFrameCounts::partialLineAfterTheDeclaredFramesIsDropped()
{
    const ClipText text("walk_cmu_05_01.bvh");
    const Motion full = test::loadClip("walk_cmu_05_01.bvh");
    // All 599 frames, then the start of one more: the header is right about
    // the complete lines, and the partial one is not a frame.
    std::string cut = text.whole(599);
    cut += text.lines[0].substr(0, 40);
    QTemporaryDir folder;
    std::vector<FormatWarning> warnings;
    BvhReader::Options options;
    options.warnings = &warnings;
    const Motion motion = BvhReader::readFile(writeCopy(folder, cut), options);
    QCOMPARE(motion.frameCount(), 599);
    QVERIFY(isPrefixOf(motion, full));
    QCOMPARE(warnings.size(), size_t(1));
    QCOMPARE(warnings[0].line, text.firstFrameLine + 599);
    QVERIFY2(warnings[0].reason.find("partial frame") != std::string::npos, warnings[0].reason.c_str());
}

void TestBvhReaderFrameCounts::textAfterTheFramesIsRefused()
{
    const ClipText text("walk_cmu_05_01.bvh");
    QTemporaryDir folder;
    for (const bool allowTruncated : {false, true}) {
        BvhReader::Options options;
        options.allowTruncated = allowTruncated;
        const std::string path = writeCopy(folder, text.whole(599) + "# exported by a tool\r\n");
        try {
            BvhReader::readFile(path, options);
            QFAIL("text after the frames was accepted");
        } catch (const FormatError& e) {
            QCOMPARE(e.kind(), FormatError::Kind::BadInput);
            QVERIFY(!e.truncation());
            QCOMPARE(e.line(), text.firstFrameLine + 599);
            QVERIFY2(e.reason().find("bad number '#'") == 0, e.what());
            QVERIFY2(e.reason().find("Frames: on line " + std::to_string(text.framesLine) +
                                     " says 599; is this text after the frames?") != std::string::npos,
                     e.what());
        }
    }
}

void TestBvhReaderFrameCounts::absurdHeaderAllocatesByTheLines()
{
    // A header claiming billions of frames over 208 lines: refused, and when
    // truncation is allowed, storage for the 208 lines present only.
    const ClipText text("walk_cmu_05_01.bvh");
    std::string cut = text.headSaying(int64_t(1) << 40);
    for (int f = 0; f < 208; ++f)
        cut += text.lines[size_t(f)];
    QTemporaryDir folder;
    const std::string path = writeCopy(folder, cut);
    try {
        BvhReader::readFile(path);
        QFAIL("a truncated file was read");
    } catch (const FormatError& e) {
        QVERIFY(e.truncation());
        QCOMPARE(e.truncation()->completeFrames, 208);
        QCOMPARE(e.truncation()->declaredFrames, int64_t(1) << 40);
    }
    BvhReader::Options options;
    options.allowTruncated = true;
    const Motion motion = BvhReader::readFile(path, options);
    QCOMPARE(motion.frameCount(), 208);
    QCOMPARE(motion.rotations().capacity(), size_t(208) * size_t(motion.jointCount()));
}

void TestBvhReaderFrameCounts::readMotionPassesTheOptions()
{
    const ClipText text("dance_cmu_05_02.bvh");
    QTemporaryDir folder;
    const std::string path = writeCopy(folder, text.cut(300, 17), "dance.BVH");
    QVERIFY_THROWS_EXCEPTION(FormatError, readMotion(path));
    std::vector<FormatWarning> warnings;
    MotionReadOptions options;
    options.allowTruncated = true;
    options.warnings = &warnings;
    QCOMPARE(readMotion(path, options).frameCount(), 300);
    QCOMPARE(warnings.size(), size_t(1));
}

QTEST_APPLESS_MAIN(TestBvhReaderFrameCounts)
#include "test_bvhreader_framecounts.moc"
