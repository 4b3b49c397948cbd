#include <formats/bvhreader.h>
#include <motion/rotation.h>
#include <runtime/parallel.h>

#include "testdata.h"

#include <QTemporaryDir>
#include <QTest>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

#include <sys/stat.h>

using namespace kinema;

namespace {

std::string readBytes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

// An independent reference for one frame: the frame line split with
// std::strtod and each joint's rotation composed from Eigen angle-axis
// factors in channel order (R = R1 * R2 * R3 for "C1 C2 C3").
struct ReferenceFrame {
    std::vector<Eigen::Quaterniond> rotations;
    std::vector<Eigen::Vector3d> translations;  // by joint; offset where there is no position channel
};

std::vector<std::string> frameLines(const std::string& text)
{
    std::vector<std::string> lines;
    const size_t frameTime = text.find("Frame Time:");
    std::istringstream in(text.substr(text.find('\n', frameTime) + 1));
    std::string line;
    while (std::getline(in, line)) {
        if (line.find_first_not_of(" \t\r") != std::string::npos)
            lines.push_back(line);
    }
    return lines;
}

ReferenceFrame referenceFrame(const Skeleton& skeleton, const std::string& line)
{
    std::vector<double> values;
    const char* p = line.c_str();
    char* end = nullptr;
    for (double v = std::strtod(p, &end); end != p; v = std::strtod(p, &end)) {
        values.push_back(v);
        p = end;
    }
    ReferenceFrame frame;
    size_t next = 0;
    for (const Joint& joint : skeleton.joints()) {
        Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
        Eigen::Vector3d t = joint.offset;
        for (Channel c : joint.channels) {
            const double v = values.at(next++);
            if (isPositionChannel(c)) {
                t[channelAxis(c)] = v;
            } else {
                q = q * Eigen::Quaterniond(
                            Eigen::AngleAxisd(v * std::numbers::pi / 180.0, Eigen::Vector3d::Unit(channelAxis(c))));
            }
        }
        frame.rotations.push_back(q);
        frame.translations.push_back(t);
    }
    return frame;
}

double rotationGap(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b)
{
    return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

// A small valid file; malformed cases are this text with one line changed.
const char* const kSmall[] = {
    "HIERARCHY",                                  // 1
    "ROOT Hips",                                  // 2
    "{",                                          // 3
    "  OFFSET 0 0 0",                             // 4
    "  CHANNELS 3 Xposition Yposition Zrotation",  // 5
    "  JOINT Chest",                              // 6
    "  {",                                        // 7
    "    OFFSET 0 1 0",                           // 8
    "    CHANNELS 1 Zrotation",                   // 9
    "    End Site",                               // 10
    "    {",                                      // 11
    "      OFFSET 0 1 0",                         // 12
    "    }",                                      // 13
    "  }",                                        // 14
    "}",                                          // 15
    "MOTION",                                     // 16
    "Frames: 2",                                  // 17
    "Frame Time: 0.1",                            // 18
    "1 2 3 4",                                    // 19
    "5 6 7 8",                                    // 20
};
constexpr int kSmallLines = sizeof kSmall / sizeof kSmall[0];

// kSmall with line `line` (1-based) replaced; an empty replacement keeps it,
// nullptr removes it.
QByteArray small(int line = 0, const char* replacement = "")
{
    QByteArray text;
    for (int i = 1; i <= kSmallLines; ++i) {
        if (i == line && replacement == nullptr)
            continue;
        text += (i == line && *replacement) ? replacement : kSmall[i - 1];
        text += '\n';
    }
    return text;
}

QByteArray smallWithFrames(const char* framesLine, const char* data)
{
    QByteArray text;
    for (int i = 1; i <= 16; ++i)
        text += QByteArray(kSmall[i - 1]) + '\n';
    text += QByteArray(framesLine) + "\nFrame Time: 0.1\n" + data;
    return text;
}

// A chain of `depth` joints below the root.
std::string chain(int depth)
{
    std::string text = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\n";
    for (int i = 0; i < depth; ++i)
        text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 1 Zrotation\n";
    for (int i = 0; i <= depth; ++i)
        text += "}\n";
    text += "MOTION\nFrames: 1\nFrame Time: 0.1\n";
    for (int i = 0; i <= depth; ++i)
        text += "1 ";
    return text + "\n";
}

Motion readBytesAsBvh(const QByteArray& text, const BvhReader::Options& options = {})
{
    return BvhReader::readText(std::string_view(text.constData(), static_cast<size_t>(text.size())), "test.bvh",
                               options);
}

}  // namespace

class TestBvhReader : public QObject {
    Q_OBJECT

private slots:
    void shippedClips_data();
    void shippedClips();
    void framesMatchIndependentReference_data();
    void framesMatchIndependentReference();
    void rotationOrders_data();
    void rotationOrders();
    void mixedOrdersOf3dsMaxFile();
    void positionChannelsOnNonRootJoint();
    void crlfAndLfGiveEqualResults();
    void threadedEqualsSingleThreaded();
    void numberTokens_data();
    void numberTokens();
    void headerVariants();
    void zeroFramesIsValid();
    void firstRootOnlyReadsTheFirstSkeleton();
    void deepButSaneNestingIsRead();
    void progressAndCancel();
    void missingFileIsAnIoError();
    void readsFromAPipe();
    void malformedInput_data();
    void malformedInput();
};

void TestBvhReader::shippedClips_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("joints");
    QTest::addColumn<int>("endSites");
    QTest::addColumn<int>("frames");
    QTest::addColumn<int>("channels");
    QTest::addColumn<double>("frameTime");
    QTest::addColumn<QString>("root");
    // From tests/data/mocap/SOURCES.md.
    QTest::newRow("walk") << "walk_cmu_05_01.bvh" << 31 << 7 << 599 << 96 << 0.0083333 << "Hips";
    QTest::newRow("run iclone") << "run_cmu_02_03_iclone.bvh" << 101 << 41 << 86 << 306 << 0.016667 << "RL_BoneRoot";
    QTest::newRow("jump") << "jump_cmu_01_01.bvh" << 31 << 7 << 2752 << 96 << 0.0083333 << "Hips";
    QTest::newRow("punch") << "punch_cmu_02_05_iclone.bvh" << 100 << 41 << 927 << 303 << 0.016667 << "CC_Base_Hip";
    QTest::newRow("armgesture") << "armgesture_cmu_02_10_iclone.bvh" << 100 << 41 << 1323 << 303 << 0.016667
                                << "CC_Base_Hip";
    QTest::newRow("dance") << "dance_cmu_05_02.bvh" << 31 << 7 << 1124 << 96 << 0.0083333 << "Hips";
    QTest::newRow("basketball") << "long_basketball_cmu_06_13.bvh" << 31 << 7 << 4906 << 96 << 0.0083333 << "Hips";
    QTest::newRow("3dsmax") << "walk_cmu_131_01_3dsmax.bvh" << 31 << 7 << 994 << 96 << 0.0083333 << "Hips";
    QTest::newRow("makehuman") << "runleap_cmu_49_04_makehuman.bvh" << 165 << 47 << 252 << 498 << 0.04 << "hip";
}

void TestBvhReader::shippedClips()
{
    QFETCH(QString, file);
    QFETCH(int, joints);
    QFETCH(int, endSites);
    QFETCH(int, frames);
    QFETCH(int, channels);
    QFETCH(double, frameTime);
    QFETCH(QString, root);

    const Motion motion = test::loadClip(file.toUtf8().constData());
    const Skeleton& skeleton = motion.skeleton();
    QCOMPARE(skeleton.jointCount(), joints);
    QCOMPARE(skeleton.endSiteCount(), endSites);
    QCOMPARE(motion.frameCount(), frames);
    QCOMPARE(skeleton.channelCount(), channels);
    QCOMPARE(motion.frameTime(), frameTime);
    QCOMPARE(QString::fromStdString(skeleton.joint(0).name), root);
    QCOMPARE(skeleton.joint(0).parent, -1);
    QCOMPARE(skeleton.translatedJointCount(), 1);  // every shipped clip moves its root only
    QCOMPARE(skeleton.joint(0).translationSlot, 0);
    for (int j = 1; j < joints; ++j)
        QVERIFY(skeleton.joint(j).parent >= 0 && skeleton.joint(j).parent < j);
    QCOMPARE(motion.rotations().size(), size_t(frames) * joints);
    for (const Eigen::Quaterniond& q : motion.rotations())
        QVERIFY(std::isfinite(q.w()) && std::abs(q.norm() - 1.0) < 1e-12);
}

void TestBvhReader::framesMatchIndependentReference_data()
{
    QTest::addColumn<QString>("file");
    for (const char* clip : test::kAllClips)
        QTest::newRow(clip) << clip;
}

void TestBvhReader::framesMatchIndependentReference()
{
    QFETCH(QString, file);
    const std::string path = test::mocapPath(file.toUtf8().constData());
    const Motion motion = BvhReader::readFile(path);
    const std::vector<std::string> lines = frameLines(readBytes(path));
    QCOMPARE(int(lines.size()), motion.frameCount());
    for (int f : {0, 1, motion.frameCount() / 2, motion.frameCount() - 1}) {
        const ReferenceFrame reference = referenceFrame(motion.skeleton(), lines[f]);
        for (int j = 0; j < motion.jointCount(); ++j) {
            if (rotationGap(motion.rotation(f, j), reference.rotations[j]) > 1e-14)
                QFAIL(qPrintable(QString("frame %1 joint %2: rotation differs").arg(f).arg(j)));
            if ((motion.localTranslation(f, j) - reference.translations[j]).norm() > 0.0)
                QFAIL(qPrintable(QString("frame %1 joint %2: translation differs").arg(f).arg(j)));
        }
    }
}

void TestBvhReader::rotationOrders_data()
{
    QTest::addColumn<int>("order");
    for (RotationOrder order : kAllRotationOrders)
        QTest::newRow(std::string(rotationOrderName(order)).c_str()) << int(order);
}

void TestBvhReader::rotationOrders()
{
    QFETCH(int, order);
    const auto rotationOrder = static_cast<RotationOrder>(order);
    const auto axes = rotationAxes(rotationOrder);
    const double byAxis[3] = {10.0, -35.0, 127.5};  // X, Y, Z in degrees
    std::string channels, values;
    for (int axis : axes) {
        channels += std::string(" ") + "XYZ"[axis] + "rotation";
        values += " " + std::to_string(byAxis[axis]);
    }
    const std::string text = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3" + channels +
                             "\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.5\n" + values + "\n";
    const Motion motion = BvhReader::readText(text, "orders.bvh");
    QCOMPARE(motion.skeleton().joint(0).rotationOrder, rotationOrder);

    // "C1 C2 C3" means R = R1 * R2 * R3: the first listed axis is outermost.
    Eigen::Quaterniond expected = Eigen::Quaterniond::Identity();
    for (int axis : axes)
        expected = expected * Eigen::AngleAxisd(byAxis[axis] * std::numbers::pi / 180.0, Eigen::Vector3d::Unit(axis));
    QVERIFY(rotationGap(motion.rotation(0, 0), expected) < 1e-15);
    QVERIFY(rotationGap(motion.rotation(0, 0), quaternionFromEuler({10.0, -35.0, 127.5}, rotationOrder)) < 1e-15);
    // The end site one unit up lands where the rotation takes it.
    const Eigen::Vector3d tip = motion.rotation(0, 0) * Eigen::Vector3d::UnitY();
    QVERIFY((tip - expected * Eigen::Vector3d::UnitY()).norm() < 1e-14);
}

void TestBvhReader::mixedOrdersOf3dsMaxFile()
{
    const Motion motion = test::loadClip("walk_cmu_131_01_3dsmax.bvh");
    const Skeleton& skeleton = motion.skeleton();
    int zxy = 0, zyx = 0;
    for (const Joint& joint : skeleton.joints()) {
        zxy += joint.rotationOrder == RotationOrder::ZXY;
        zyx += joint.rotationOrder == RotationOrder::ZYX;
    }
    QCOMPARE(zxy, 12);  // the arm and hand joints
    QCOMPARE(zyx, 19);
    for (const char* name : {"LeftShoulder", "LeftElbow", "LeftWrist", "RightShoulder", "RightElbow", "RightWrist"}) {
        const int j = skeleton.findJoint(name);
        QVERIFY2(j >= 0, name);
        QCOMPARE(skeleton.joint(j).rotationOrder, RotationOrder::ZXY);
        QCOMPARE(skeleton.joint(j).channels,
                 (std::vector<Channel>{Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}));
    }
    for (const char* name : {"LeftCollar", "LeftHip", "Chest"})
        QCOMPARE(skeleton.joint(skeleton.findJoint(name)).rotationOrder, RotationOrder::ZYX);

    // Reading a ZXY joint as ZYX would give another rotation: check the values
    // landed with the right order on a frame where the elbow moves.
    const int elbow = skeleton.findJoint("LeftElbow");
    const std::vector<std::string> lines = frameLines(readBytes(test::mocapPath("walk_cmu_131_01_3dsmax.bvh")));
    const ReferenceFrame reference = referenceFrame(skeleton, lines[500]);
    QVERIFY(rotationGap(motion.rotation(500, elbow), reference.rotations[elbow]) < 1e-14);
    const Eigen::Vector3d angles = eulerFromQuaternion(motion.rotation(500, elbow), RotationOrder::ZXY);
    QVERIFY(rotationGap(quaternionFromEuler(angles, RotationOrder::ZYX), motion.rotation(500, elbow)) > 1e-3);
}

void TestBvhReader::positionChannelsOnNonRootJoint()
{
    const std::string text = "HIERARCHY\nROOT base\n{\n\tOFFSET 1 2 3\n\tCHANNELS 6 Xposition Yposition Zposition "
                             "Zrotation Yrotation Xrotation\n\tJOINT slider\n\t{\n\t\tOFFSET 10 20 30\n\t\tCHANNELS 3 "
                             "Yposition Xrotation Zposition\n\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 0 1\n\t\t}\n\t}\n}\n"
                             "MOTION\nFrames: 2\nFrame Time: 0.04\n"
                             "5 6 7 0 0 0 -4 90 8\n"
                             "0 0 0 0 0 0 2.5 0 -1\n";
    const Motion motion = BvhReader::readText(text, "slider.bvh");
    const Skeleton& skeleton = motion.skeleton();
    QCOMPARE(skeleton.translatedJointCount(), 2);
    QCOMPARE(skeleton.joint(1).translationSlot, 1);
    // Position channels replace the offset's components; X keeps the offset's 10.
    QCOMPARE(motion.localTranslation(0, 1), Eigen::Vector3d(10, -4, 8));
    QCOMPARE(motion.localTranslation(1, 1), Eigen::Vector3d(10, 2.5, -1));
    QCOMPARE(motion.localTranslation(0, 0), Eigen::Vector3d(5, 6, 7));
    QCOMPARE(motion.localTranslation(1, 0), Eigen::Vector3d(0, 0, 0));
    const Eigen::Quaterniond rx90(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()));
    QVERIFY(rotationGap(motion.rotation(0, 1), rx90) < 1e-15);
}

void TestBvhReader::crlfAndLfGiveEqualResults()
{
    const std::string crlf = readBytes(test::mocapPath("walk_cmu_05_01.bvh"));
    QVERIFY(crlf.find("\r\n") != std::string::npos);
    std::string lf;
    for (char c : crlf) {
        if (c != '\r')
            lf += c;
    }
    std::string spaces = lf;  // tabs to spaces, and no trailing blanks
    for (char& c : spaces) {
        if (c == '\t')
            c = ' ';
    }
    const Motion a = BvhReader::readText(crlf, "crlf.bvh");
    const Motion b = BvhReader::readText(lf, "lf.bvh");
    const Motion c = BvhReader::readText(spaces, "spaces.bvh");
    QCOMPARE(a.frameCount(), b.frameCount());
    QVERIFY(a.rotations() == b.rotations());
    QVERIFY(a.translations() == b.translations());
    QVERIFY(a.rotations() == c.rotations());
    QCOMPARE(a.skeleton().joint(5).name, c.skeleton().joint(5).name);
}

void TestBvhReader::threadedEqualsSingleThreaded()
{
    // The long clip is big enough for the reader to split it over threads
    // (where the machine has more than one core).
    BvhReader::Options single;
    single.maxThreads = 1;
    const Motion one = BvhReader::readFile(test::mocapPath("long_basketball_cmu_06_13.bvh"), single);
    const Motion many = test::loadClip("long_basketball_cmu_06_13.bvh");
    QCOMPARE(one.frameCount(), many.frameCount());
    QVERIFY(one.rotations() == many.rotations());
    QVERIFY(one.translations() == many.translations());

    // An error in the second half is found (and named) as well.
    std::string text = readBytes(test::mocapPath("long_basketball_cmu_06_13.bvh"));
    const size_t at = text.rfind("\n", text.size() - 100);
    text.insert(at + 1, "x");
    const int lastLine = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
    try {
        BvhReader::readText(text, "broken.bvh");
        QFAIL("no error");
    } catch (const FormatError& e) {
        QCOMPARE(e.line(), lastLine);
        QVERIFY2(e.reason().find("bad number 'x") != std::string::npos, e.what());
    }
}

void TestBvhReader::numberTokens_data()
{
    QTest::addColumn<QString>("token");
    for (const char* token : {"0",
                              "-0",
                              "1",
                              "+1",
                              "-1.5",
                              ".0083333",
                              "-.5",
                              "5.",
                              "1e-05",
                              "1E+2",
                              "-2.5e3",
                              "0.000000",
                              "179.999893",
                              "-0.000069",
                              "105.214226",
                              "0.1234567890123456789012345",
                              "123456789.01234567890123",
                              "9007199.254740993",
                              "1e-300",
                              "123456789012.5",
                              "000012.50"})
        QTest::newRow(token) << token;
}

void TestBvhReader::numberTokens()
{
    QFETCH(QString, token);
    const std::string t = token.toStdString();
    const std::string text = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition\n}\nMOTION\nFrames: 1\n"
                             "Frame Time: 1\n" +
                             t + "\n";
    const Motion motion = BvhReader::readText(text, "number.bvh");
    // Correctly rounded: the same double as strtod.
    QCOMPARE(motion.localTranslation(0, 0).x(), std::strtod(t.c_str(), nullptr));
}

void TestBvhReader::headerVariants()
{
    // A byte order mark, keywords in other cases, blanks before colons, a
    // brace on the name's line, names with dots, and blank lines between frames.
    const std::string text = "\xEF\xBB\xBFhierarchy\r\nRoot eye.l {\r\n offset 0 0 0\r\n channels 2 xposition "
                             "ZROTATION\r\n End site {\r\n OFFSET 0 1 0 }\r\n}\r\nMotion\r\nFrames : 3\r\n"
                             "Frame  Time :.5\r\n1 2\r\n\r\n \t\r\n3 4\r\n5 6";
    const Motion motion = BvhReader::readText(text, "variants.bvh");
    QCOMPARE(motion.skeleton().joint(0).name, std::string("eye.l"));
    QCOMPARE(motion.frameCount(), 3);
    QCOMPARE(motion.frameTime(), 0.5);
    QCOMPARE(motion.localTranslation(2, 0).x(), 5.0);
    QCOMPARE(motion.skeleton().endSiteCount(), 1);
}

void TestBvhReader::zeroFramesIsValid()
{
    const Motion motion = readBytesAsBvh(small(17, "Frames: 0").left(small().indexOf("1 2 3 4")));
    QCOMPARE(motion.frameCount(), 0);
    QCOMPARE(motion.jointCount(), 2);
    QCOMPARE(motion.skeleton().endSiteCount(), 1);
    QCOMPARE(motion.frameTime(), 0.1);
}

void TestBvhReader::firstRootOnlyReadsTheFirstSkeleton()
{
    const QByteArray text = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 2 Xposition Zrotation\nEnd Site\n{\n"
                            "OFFSET 0 1 0\n}\n}\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n}\n"
                            "MOTION\nFrames: 2\nFrame Time: 0.1\n1 90 7 7 7\n2 0 8 8 8\n";
    try {
        readBytesAsBvh(text);
        QFAIL("several ROOTs were accepted");
    } catch (const FormatError& e) {
        QCOMPARE(e.line(), 11);
        QVERIFY2(e.reason().find("firstRootOnly") != std::string::npos, e.what());
    }
    BvhReader::Options options;
    options.firstRootOnly = true;
    const Motion motion = readBytesAsBvh(text, options);
    QCOMPARE(motion.jointCount(), 1);  // the second ROOT may reuse the first one's names
    QCOMPARE(motion.skeleton().channelCount(), 2);
    QCOMPARE(motion.frameCount(), 2);
    QCOMPARE(motion.localTranslation(1, 0).x(), 2.0);
    // The second skeleton's values still have to be there.
    QVERIFY_THROWS_EXCEPTION(FormatError, readBytesAsBvh(QByteArray(text).replace("2 0 8 8 8", "2 0 8 8"), options));
}

void TestBvhReader::deepButSaneNestingIsRead()
{
    const Motion motion = BvhReader::readText(chain(BvhReader::kMaxDepth - 1), "deep.bvh");
    QCOMPARE(motion.jointCount(), BvhReader::kMaxDepth);
    QCOMPARE(motion.skeleton().depth(motion.jointCount() - 1), BvhReader::kMaxDepth - 1);
}

void TestBvhReader::progressAndCancel()
{
    std::vector<double> seen;
    BvhReader::Options options;
    options.progress = [&](double fraction) {
        seen.push_back(fraction);
        return true;
    };
    BvhReader::readFile(test::mocapPath("jump_cmu_01_01.bvh"), options);
    QVERIFY(seen.size() >= 2);
    QVERIFY(std::is_sorted(seen.begin(), seen.end()));
    QCOMPARE(seen.back(), 1.0);

    options.progress = [](double) { return false; };
    try {
        BvhReader::readFile(test::mocapPath("jump_cmu_01_01.bvh"), options);
        QFAIL("not cancelled");
    } catch (const FormatError& e) {
        QCOMPARE(e.kind(), FormatError::Kind::Cancelled);
    }
}

void TestBvhReader::missingFileIsAnIoError()
{
    QTemporaryDir dir;
    for (const std::string& path : {dir.path().toStdString() + "/absent.bvh", dir.path().toStdString()}) {
        try {
            BvhReader::readFile(path);
            QFAIL("no error");
        } catch (const FormatError& e) {
            QCOMPARE(e.kind(), FormatError::Kind::Io);
            QCOMPARE(e.file(), path);
            QCOMPARE(e.line(), 0);
        }
    }
}

void TestBvhReader::readsFromAPipe()
{
    // A pipe cannot be mapped: the reader falls back to reading it.
    QTemporaryDir dir;
    const std::string path = dir.path().toStdString() + "/pipe.bvh";
    QCOMPARE(::mkfifo(path.c_str(), 0600), 0);
    const std::string text = readBytes(test::mocapPath("run_cmu_02_03_iclone.bvh"));
    runtime::BackgroundJob writer([&] { std::ofstream(path, std::ios::binary) << text; });
    const Motion motion = BvhReader::readFile(path);
    writer.wait();
    QCOMPARE(motion.frameCount(), 86);
    QVERIFY(motion.rotations() == BvhReader::readText(text, "same.bvh").rotations());
}

void TestBvhReader::malformedInput_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("message");

    QTest::newRow("empty file") << QByteArray() << 0 << "empty";
    QTest::newRow("only blanks") << QByteArray(" \r\n\t\n") << 0 << "empty";
    QTest::newRow("binary bytes") << QByteArray("\x7f"
                                                "ELF\x02\x01\x01\x00\x00",
                                                9)
                                  << 1 << "binary data";
    QTest::newRow("not a bvh file") << QByteArray("<?xml version=\"1.0\"?>\n") << 1 << "expected HIERARCHY";
    QTest::newRow("utf-16 garbage") << QByteArray("\xff\xfeH\x00I\x00", 6) << 1 << "binary data";
    QTest::newRow("truncated in hierarchy")
        << small().left(small().indexOf("  JOINT")) << 6 << "ends inside joint 'Hips'";
    QTest::newRow("truncated after ROOT") << QByteArray("HIERARCHY\nROOT Hips\n") << 3 << "'{' expected";
    QTest::newRow("truncated after hierarchy")
        << small().left(small().indexOf("MOTION")) << 16 << "MOTION section is missing";
    QTest::newRow("truncated after MOTION")
        << small().left(small().indexOf("Frames")) << 17 << "Frames: line is missing";
    QTest::newRow("truncated before data")
        << small().left(small().indexOf("1 2 3 4")) << 19 << "ends after 0 of the 2 frames";
    QTest::newRow("truncated in a frame")
        << small().left(small().size() - 4) << 20 << "ends after 1 of the 2 frames that Frames: on line 17 declares; "
                                                      "line 20 holds a partial frame (2 of 4 values)";
    QTest::newRow("missing open brace") << small(7, "    OFFSET 0 1 0") << 7 << "expected '{' after JOINT 'Chest'";
    QTest::newRow("missing close brace") << small(14, nullptr) << 15
                                         << "'MOTION' inside joint 'Hips': a '}' is missing";
    QTest::newRow("extra close brace") << small(15, "}}") << 15 << "'}' without a matching '{'";
    QTest::newRow("no hierarchy keyword") << small(1, "HIERACHY") << 1 << "expected HIERARCHY";
    QTest::newRow("no root") << small(2, "JOINT Hips") << 2 << "expected ROOT after HIERARCHY";
    QTest::newRow("root without name") << small(2, "ROOT") << 2 << "ROOT without a name";
    QTest::newRow("joint without name") << small(6, "JOINT {") << 6 << "JOINT without a name";
    QTest::newRow("channels count too high")
        << small(5, "CHANNELS 4 Xposition Yposition Zrotation") << 5 << "CHANNELS says 4 but lists 3 channel names";
    QTest::newRow("channels count too low") << small(5, "CHANNELS 2 Xposition Yposition Zrotation") << 5
                                            << "CHANNELS says 2 but lists more channel names ('Zrotation'";
    QTest::newRow("channels count not a number") << small(9, "CHANNELS one Zrotation") << 9 << "count from 0 to 6";
    QTest::newRow("channels count absurd") << small(9, "CHANNELS 99999999999 Zrotation") << 9 << "count from 0 to 6";
    QTest::newRow("channels count missing") << small(9, "CHANNELS") << 9 << "found nothing";
    QTest::newRow("unknown channel") << small(9, "CHANNELS 1 Wrotation") << 9 << "unknown channel name 'Wrotation'";
    QTest::newRow("channel twice") << small(5, "CHANNELS 3 Xposition Xposition Zrotation") << 5 << "listed twice";
    QTest::newRow("offset short") << small(8, "OFFSET 0 1") << 8 << "OFFSET has 2 numbers, needs 3";
    QTest::newRow("offset long") << small(8, "OFFSET 0 1 2 3") << 8 << "more than 3 numbers";
    QTest::newRow("offset bad token") << small(8, "OFFSET 0 one 0") << 8 << "bad number 'one' in OFFSET";
    QTest::newRow("offset nan") << small(8, "OFFSET 0 nan 0") << 8 << "bad number 'nan'";
    QTest::newRow("offset inf") << small(8, "OFFSET -inf 0 0") << 8 << "bad number '-inf'";
    QTest::newRow("offset huge") << small(8, "OFFSET 1e300 0 0") << 8 << "number out of range '1e300'";
    QTest::newRow("no offset") << small(8, nullptr) << 9 << "joint 'Chest' has no OFFSET";
    QTest::newRow("no channels") << small(9, nullptr) << 9 << "joint 'Chest' has no CHANNELS line";
    QTest::newRow("second offset") << small(9, "OFFSET 0 0 0") << 9 << "a second OFFSET";
    QTest::newRow("end site misspelt") << small(10, "End Sight") << 10 << "expected 'End Site'";
    QTest::newRow("end site without offset") << small(12, "CHANNELS 0") << 12 << "expected OFFSET in End Site";
    QTest::newRow("end site not closed") << small(13, "OFFSET 1 1 1") << 13 << "expected '}' to close the End Site";
    QTest::newRow("unknown keyword") << small(9, "CHANELS 1 Zrotation") << 9 << "unexpected 'CHANELS'";
    QTest::newRow("two roots") << small(15, "} ROOT Other { OFFSET 0 0 0 CHANNELS 0 }") << 15 << "second ROOT";
    QTest::newRow("duplicate name") << small(6, "JOINT Hips") << 6 << "duplicate joint name 'Hips' (also on line 2)";
    QTest::newRow("no frames line") << small(17, "Frame: 2") << 17 << "expected 'Frames: <count>'";
    QTest::newRow("negative frames") << small(17, "Frames: -2") << 17 << "whole number";
    QTest::newRow("fractional frames") << small(17, "Frames: 2.5") << 17 << "whole number";
    QTest::newRow("frames beyond any file") << small(17, "Frames: 99999999999999999999") << 17 << "far more frames";
    QTest::newRow("no frame time") << small(18, "Frame Rate: 30") << 18 << "expected 'Frame Time: <seconds>'";
    QTest::newRow("zero frame time") << small(18, "Frame Time: 0") << 18 << "positive";
    QTest::newRow("negative frame time") << small(18, "Frame Time: -0.1") << 18 << "positive";
    QTest::newRow("nan frame time") << small(18, "Frame Time: nan") << 18 << "positive";
    QTest::newRow("text after frame time")
        << small(18, "Frame Time: 0.1 fps") << 18 << "unexpected 'fps' after the frame time";
    QTest::newRow("brace after frame time")
        << small(18, "Frame Time: 0.1 }") << 18 << "unexpected text after the frame time";
    QTest::newRow("text after frames") << small(17, "Frames: 2 frames") << 17
                                       << "unexpected 'frames' after the frame count";
    QTest::newRow("too few values") << small(19, "1 2 3") << 19 << "frame 0 has 3 values, but the hierarchy declares 4";
    QTest::newRow("too few values, bad last")
        << small(20, "5 x") << 20 << "bad number 'x' as value 2 of 4 on frame 1";
    QTest::newRow("too many values") << small(19, "1 2 3 4 5 6") << 19 << "frame 0 has 6 values";
    QTest::newRow("bad token") << small(20, "5 6 7.0.1 8") << 20 << "bad number '7.0.1' as value 3 of 4 on frame 1";
    QTest::newRow("comma decimal") << small(19, "1 2,5 3 4") << 19 << "bad number '2,5'";
    QTest::newRow("lone sign") << small(19, "1 - 3 4") << 19 << "bad number '-'";
    QTest::newRow("lone point") << small(19, "1 . 3 4") << 19 << "bad number '.'";
    QTest::newRow("exponent without digits") << small(19, "1 2e 3 4") << 19 << "bad number '2e'";
    QTest::newRow("nan value") << small(19, "1 2 nan 4") << 19 << "bad number 'nan'";
    QTest::newRow("infinity value") << small(20, "5 6 7 inf") << 20 << "bad number 'inf'";
    QTest::newRow("overflowing value") << small(20, "5 6 1e999 8") << 20 << "number out of range '1e999'";
    QTest::newRow("huge value") << small(20, "5 6 1e13 8") << 20 << "number out of range '1e13'";
    QTest::newRow("garbage bytes in data") << small(20, "5 6 \xc3\x28\xff 8") << 20 << "bad number '\\xc3(\\xff'";
    QTest::newRow("nul byte in data") << small().replace("5 6 7 8", QByteArray("5 6 7\0 8", 8)) << 20
                                      << "binary data (byte 0x00)";
    QTest::newRow("frames header says more")
        << small(17, "Frames: 3") << 21 << "the file ends after 2 of the 3 frames that Frames: on line 17 declares";
    QTest::newRow("frames header absurd")
        << small(17, "Frames: 99999999999") << 21 << "ends after 2 of the 99999999999 frames";
    QTest::newRow("frames header lies with blank tail")
        << smallWithFrames("Frames: 4", "1 2 3 4\n\n5 6 7 8\n\n\n") << 22 << "ends after 2 of the 4 frames";
    QTest::newRow("text after the frames")
        << smallWithFrames("Frames: 2", "1 2 3 4\n5 6 7 8\nEND OF MOTION\n") << 21
        << "bad number 'END' as value 1 of 4 on frame 2 (Frames: on line 17 says 2; is this text after the frames?)";
    QTest::newRow("too deep") << QByteArray::fromStdString(chain(BvhReader::kMaxDepth)) << 2 + 4 * BvhReader::kMaxDepth
                              << "nested deeper than 1024 levels";
}

void TestBvhReader::malformedInput()
{
    QFETCH(QByteArray, text);
    QFETCH(int, line);
    QFETCH(QString, message);
    try {
        readBytesAsBvh(text);
        QFAIL("the malformed text was accepted");
    } catch (const FormatError& e) {
        QCOMPARE(e.kind(), FormatError::Kind::BadInput);
        QCOMPARE(e.file(), std::string("test.bvh"));
        QVERIFY2(e.reason().find(message.toStdString()) != std::string::npos, e.what());
        if (e.line() != line)
            QFAIL(qPrintable(QString("line %1, expected %2: %3").arg(e.line()).arg(line).arg(e.what())));
        QVERIFY(std::string(e.what()).find("test.bvh:") == 0);
    }
}

QTEST_APPLESS_MAIN(TestBvhReader)
#include "test_bvhreader.moc"
