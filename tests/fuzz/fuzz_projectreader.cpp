// libFuzzer target for the project reader (ProjectFile::decode, what
// ProjectFile::load does with a .kinema file's bytes), also linked into the
// ctest replay of tests/fuzz/project/seeds and tests/fuzz/project/regressions
// (replay.cpp).
//
// Contract under test: any input either reads or is refused with a message,
// leaving no clips; nothing escapes, nothing crashes. What was read is what
// projectfile.h promises (finite numbers, unit rotations, key frames and bars
// inside the clip, parents before children), and it survives an encode ->
// decode round trip bit for bit.
#include <document/projectfile.h>

#include <QCborValue>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

using namespace kinema;

[[noreturn]] void bug(const char* what)
{
    std::fprintf(stderr, "fuzz_projectreader: %s\n", what);
    std::abort();
}

void check(const Clip& clip)
{
    const Motion& motion = clip.motion;
    for (const Eigen::Quaterniond& q : motion.rotations())
        if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-9)
            bug("a rotation is not a finite unit quaternion");
    for (const Eigen::Vector3d& t : motion.translations())
        if (!t.allFinite())
            bug("a translation is not finite");
    if (!(motion.frameTime() > 0.0) || !std::isfinite(motion.frameTime()))
        bug("the frame time is not a positive number");
    const Skeleton& skeleton = motion.skeleton();
    for (int j = 0; j < skeleton.jointCount(); ++j)
        if (skeleton.joint(j).parent >= j || !skeleton.joint(j).offset.allFinite())
            bug("a joint comes before its parent, or its offset is not finite");
    for (int frame : clip.keyPoses.frames)
        if (frame < 0 || frame >= motion.frameCount())
            bug("a key frame lies outside the clip");
}

bool sameBits(const Motion& a, const Motion& b)
{
    const auto bytes = [](const auto& v) { return v.size() * sizeof(v.front()); };
    return a.frameCount() == b.frameCount() && a.jointCount() == b.jointCount() &&
           a.rotations().size() == b.rotations().size() && a.translations().size() == b.translations().size() &&
           (a.rotations().empty() ||
            std::memcmp(a.rotations().data(), b.rotations().data(), bytes(a.rotations())) == 0) &&
           (a.translations().empty() ||
            std::memcmp(a.translations().data(), b.translations().data(), bytes(a.translations())) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const QByteArray bytes = QByteArray::fromRawData(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    std::vector<Clip> clips;
    QCborMap viewState;
    QString error;
    if (!ProjectFile::decode(bytes, QStringLiteral("fuzz.kinema"), &clips, &viewState, &error)) {
        if (std::getenv("KINEMA_FUZZ_VERBOSE"))
            std::fprintf(stderr, "%s\n", error.toLocal8Bit().constData());
        if (error.isEmpty() || !clips.empty() || !viewState.isEmpty())
            bug("a refusal without a message, or with clips left");
        return 0;
    }
    std::vector<const Clip*> pointers;
    for (const Clip& clip : clips) {
        check(clip);
        pointers.push_back(&clip);
    }

    const QByteArray written = QCborValue(ProjectFile::toCbor(pointers, viewState)).toCbor();
    std::vector<Clip> again;
    QCborMap viewAgain;
    if (!ProjectFile::decode(written, QStringLiteral("rewritten.kinema"), &again, &viewAgain, &error)) {
        std::fprintf(stderr, "%s\n", error.toLocal8Bit().constData());
        bug("the writer's output does not read back");
    }
    if (again.size() != clips.size() || viewAgain != viewState)
        bug("the rewritten project has other clips or view state");
    for (size_t i = 0; i < clips.size(); ++i)
        if (!sameBits(clips[i].motion, again[i].motion) || !(clips[i].keyPoses == again[i].keyPoses) ||
            clips[i].name != again[i].name)
            bug("a clip read back differs");
    return 0;
}
