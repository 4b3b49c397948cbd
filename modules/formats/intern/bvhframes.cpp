#include "bvhframes.h"

#include "../formaterror.h"
#include "bvhlexer.h"
#include "decimal.h"

#include <runtime/parallel.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <numbers>

#include <sys/mman.h>
#include <unistd.h>

namespace kinema::intern {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Far beyond any real angle or length, and small enough that sums of a deep
// chain of them stay finite in forward kinematics.
constexpr double kMaxMagnitude = 1e12;
constexpr int kCheckEvery = 512;  // frames between cancel checks and progress calls

int clampLine(int64_t line)
{
    return static_cast<int>(std::min<int64_t>(line, INT_MAX));
}

bool atLineEnd(const char* p, const char* end)
{
    return p == end || *p == '\n';
}

const char* skipBlanks(const char* p, const char* end)
{
    while (p != end && isBlank(*p))
        ++p;
    return p;
}

std::string_view tokenAt(const char* p, const char* end)
{
    const char* q = p;
    while (q != end && !isBlank(*q) && *q != '\n')
        ++q;
    return std::string_view(p, static_cast<size_t>(q - p));
}

// Counts the values on the rest of a line (for the "too many values" message).
int64_t countTokens(const char* p, const char* end)
{
    int64_t n = 0;
    for (;;) {
        p = skipBlanks(p, end);
        if (atLineEnd(p, end))
            return n;
        ++n;
        while (p != end && !isBlank(*p) && *p != '\n')
            ++p;
    }
}

// Frame-line parsing state kept apart from the hot loop's locals so the error
// paths stay out of the way.
struct LineContext {
    const std::string& file;
    int64_t line;
    int frame;
    int expected;

    [[noreturn]] void fail(const std::string& what) const
    {
        throw FormatError(FormatError::Kind::BadInput, file, clampLine(line), what);
    }

    [[noreturn]] void tooFew(int got) const
    {
        fail("frame " + std::to_string(frame) + " has " + std::to_string(got) + " values, but the hierarchy declares " +
             std::to_string(expected) + " channels (too few values on the line)");
    }

    [[noreturn]] void badValue(const char* p, const char* end, int index, DecimalStatus status) const
    {
        const std::string token = quoted(tokenAt(p, end));
        const std::string where = " as value " + std::to_string(index + 1) + " of " + std::to_string(expected) +
                                  " on frame " + std::to_string(frame);
        if (status == DecimalStatus::OutOfRange)
            fail("number out of range " + token + where);
        fail("bad number " + token + where);
    }
};

// Parses one value; on success `p` is past it.
inline double readValue(const char*& p, const char* end, int index, const LineContext& context)
{
    p = skipBlanks(p, end);
    if (atLineEnd(p, end))
        context.tooFew(index);
    double value;
    const char* start = p;
    const DecimalStatus status = parseDecimal(p, end, value);
    if (status != DecimalStatus::Ok)
        context.badValue(start, end, index, status);
    if (!(std::fabs(value) <= kMaxMagnitude))
        context.badValue(start, end, index, DecimalStatus::OutOfRange);
    return value;
}

// sin and cos of half an angle given in degrees. The half angle is reduced by
// quarter turns in degrees, which is exact (both terms are multiples of the
// angle's ulp), so the error stays within a few 1e-16 for any angle; the
// polynomials are fdlibm's __kernel_sin and __kernel_cos on [-pi/4, pi/4].
// About twice as fast as std::sin plus std::cos, and branch-free.
inline void halfAngleSinCos(double degrees, double& s, double& c)
{
    constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
    const double h = 0.5 * degrees;
    const double k = (h * (1.0 / 90.0) + kRound) - kRound;
    const double x = (h - k * 90.0) * kDegToRad;
    const double z = x * x;
    const double sr =
        8.33333333332248946124e-03 +
        z * (-1.98412698298579493134e-04 +
             z * (2.75573137070700676789e-06 + z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)));
    const double sinx = x + (z * x) * (-1.66666666666666324348e-01 + z * sr);
    const double cr = z * (4.16666666666666019037e-02 +
                           z * (-1.38888888888741095749e-03 +
                                z * (2.48015872894767294178e-05 +
                                     z * (-2.75573143513906633035e-07 +
                                          z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
    const double hz = 0.5 * z;
    const double w = 1.0 - hz;
    const double cosx = w + (((1.0 - w) - hz) + z * cr);
    const auto quadrant = static_cast<int64_t>(k);
    const bool swap = (quadrant & 1) != 0;
    const double a = swap ? cosx : sinx;
    const double b = swap ? sinx : cosx;
    s = (quadrant & 2) ? -a : a;
    c = ((quadrant + 1) & 2) ? -b : b;
}

}  // namespace

Eigen::Quaterniond eulerToQuaternion(const double degreesXYZ[3], RotationOrder order)
{
    return eulerToQuaternion(degreesXYZ, rotationAxes(order));
}

Eigen::Quaterniond eulerToQuaternion(const double degreesXYZ[3], const std::array<int, 3>& axes)
{
    // r = r * (c + s * axis), written out: the axis factor has two non-zero
    // components, so each product takes 8 multiplications instead of 16.
    double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
    for (int axis : axes) {
        const double degrees = degreesXYZ[axis];
        if (degrees == 0.0)
            continue;  // a factor of (1, 0, 0, 0): many mocap channels are zero
        double s, c;
        halfAngleSinCos(degrees, s, c);
        const double w0 = w, x0 = x, y0 = y, z0 = z;
        if (axis == 0) {
            w = w0 * c - x0 * s;
            x = x0 * c + w0 * s;
            y = y0 * c + z0 * s;
            z = z0 * c - y0 * s;
        } else if (axis == 1) {
            w = w0 * c - y0 * s;
            x = x0 * c - z0 * s;
            y = y0 * c + w0 * s;
            z = z0 * c + x0 * s;
        } else {
            w = w0 * c - z0 * s;
            x = x0 * c + y0 * s;
            y = y0 * c - x0 * s;
            z = z0 * c + w0 * s;
        }
    }
    return Eigen::Quaterniond(w, x, y, z);
}

namespace {

// Makes the pages of [begin, begin + bytes) present and writable, in up to
// `pieces` pieces over the runtime's threads: the kernel zeroes every fresh
// page, and on a VM that zeroing (the host faults its memory in) is most of
// the cost of a new buffer.
void prefault(char* begin, size_t bytes, int pieces)
{
    const auto page = static_cast<size_t>(::sysconf(_SC_PAGESIZE));
    if (page == 0 || bytes < page)
        return;
    auto populate = [page](char* from, char* to) {
        const uintptr_t first = (reinterpret_cast<uintptr_t>(from) + page - 1) / page * page;
        const uintptr_t last = reinterpret_cast<uintptr_t>(to) / page * page;
        if (last <= first)
            return;
#ifdef MADV_POPULATE_WRITE
        if (::madvise(reinterpret_cast<void*>(first), last - first, MADV_POPULATE_WRITE) == 0)
            return;
#endif
        // Older kernels: one write per page does the same, fault by fault.
        for (uintptr_t p = first; p < last; p += page)
            *reinterpret_cast<volatile char*>(p) = 0;
    };
    // Boundaries on huge page addresses, so no huge page is split between two pieces.
    constexpr uintptr_t kHugePage = uintptr_t(2) << 20;
    const uintptr_t start = reinterpret_cast<uintptr_t>(begin);
    auto boundary = [&](long t) {
        if (t == 0)
            return begin;
        if (t >= pieces)
            return begin + bytes;
        const uintptr_t at = (start + bytes / pieces * t + kHugePage - 1) / kHugePage * kHugePage;
        return begin + std::min<uintptr_t>(bytes, at - start);
    };
    runtime::runTasks(std::max(pieces, 1), [&](long t) {
        char* from = boundary(t);
        char* to = boundary(t + 1);
        if (from < to)
            populate(from, to);
    });
}

}  // namespace

Motion allocateMotion(Skeleton skeleton, int frames, double frameTime, int threads)
{
    const size_t count = static_cast<size_t>(frames) * static_cast<size_t>(skeleton.jointCount());
    Motion motion(std::move(skeleton), 0, frameTime);
    motion.rotations().reserve(count);
    const size_t bytes = count * sizeof(Eigen::Quaterniond);
    constexpr size_t kWorthIt = size_t(4) << 20;
    if (bytes >= kWorthIt) {
        // The storage is allocated but holds no objects yet: advising and
        // touching its raw bytes before resize() constructs them is fine.
        char* raw = reinterpret_cast<char*>(motion.rotations().data());
#ifdef MADV_HUGEPAGE
        const auto page = static_cast<uintptr_t>(::sysconf(_SC_PAGESIZE));
        const uintptr_t first = (reinterpret_cast<uintptr_t>(raw) + page - 1) / page * page;
        const uintptr_t last = (reinterpret_cast<uintptr_t>(raw) + bytes) / page * page;
        if (page > 0 && last > first)
            ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);  // advice only: may fail
#endif
        prefault(raw, bytes, std::max(1, threads));
    }
    motion.resize(frames);
    return motion;
}

FrameLines scanFrameLines(std::string_view data, int64_t firstLine, int chunks, int64_t limit)
{
    FrameLines result;
    chunks = std::max(1, chunks);
    const char* begin = data.data();
    const char* end = begin + data.size();
    const size_t size = data.size();
    int64_t line = firstLine;
    int64_t lastFrameLine = firstLine - 1;
    const char* p = begin;
    while (p != end) {
        const char* newline = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
        const char* lineEnd = newline ? newline : end;
        if (skipBlanks(p, lineEnd) != lineEnd) {
            if (result.count == limit)
                result.lineOfFrameAfter = line;
            const size_t k = result.splits.size();
            if (k < static_cast<size_t>(chunks) && static_cast<size_t>(p - begin) >= k * (size / chunks) &&
                result.count <= INT_MAX)
                result.splits.push_back({p, static_cast<int>(result.count), line});
            ++result.count;
            lastFrameLine = line;
            result.lastBegin = p;
        }
        if (!newline)
            break;
        p = newline + 1;
        ++line;
    }
    result.lineAfterLast = lastFrameLine + 1;
    return result;
}

int partialValueCount(const char* begin, const char* dataEnd, int valuesPerLine)
{
    int count = 0;
    const char* p = begin;
    for (;;) {
        p = skipBlanks(p, dataEnd);
        if (atLineEnd(p, dataEnd))
            break;
        if (count >= valuesPerLine)
            return -1;
        const std::string_view token = tokenAt(p, dataEnd);
        const char* q = p;
        double value = 0.0;
        const bool number = parseDecimal(q, p + token.size(), value) == DecimalStatus::Ok &&
                            q == p + token.size() && std::fabs(value) <= kMaxMagnitude;
        p += token.size();
        ++count;
        if (!number) {
            // Only the file's last value may be cut mid-number ("1.2e", "-").
            const bool numberChars = token.find_first_not_of("0123456789+-.eE") == std::string_view::npos;
            const bool lastInFile = std::all_of(p, dataEnd, [](char c) { return isBlank(c) || c == '\n'; });
            if (!numberChars || !lastInFile)
                return -1;
        }
    }
    return count < valuesPerLine ? count : -1;
}

bool parseFrames(const FramePlan& plan, const FrameLines::Split& split, int endFrame, const char* dataEnd,
                 Motion& motion, const std::string& file, const std::atomic<bool>& cancel,
                 const std::function<bool(int)>& progress)
{
    const char* p = split.begin;
    const char* end = dataEnd;
    const size_t jointCount = plan.joints.size();
    const size_t translatedCount = static_cast<size_t>(motion.skeleton().translatedJointCount());
    Eigen::Quaterniond* rotations = motion.rotations().data() + static_cast<size_t>(split.frame) * jointCount;
    Eigen::Vector3d* translations = motion.translations().data() + static_cast<size_t>(split.frame) * translatedCount;
    LineContext context{file, split.line, split.frame, plan.valuesPerLine};

    for (int frame = split.frame; frame < endFrame; ++frame) {
        // Blank lines between frames only move the line count.
        for (;;) {
            p = skipBlanks(p, end);
            if (p == end || *p != '\n')
                break;
            ++p;
            ++context.line;
        }
        context.frame = frame;
        if (p == end)
            context.tooFew(0);  // the first pass counted this line, so this is defensive only

        int index = 0;
        for (size_t j = 0; j < jointCount; ++j) {
            const JointPlan& joint = plan.joints[j];
            double angles[3] = {0.0, 0.0, 0.0};
            double position[3] = {joint.offset.x(), joint.offset.y(), joint.offset.z()};
            for (int c = 0; c < joint.channelCount; ++c) {
                const double value = readValue(p, end, index++, context);
                const unsigned char kind = joint.channels[c];
                if (kind < 3)
                    position[kind] = value;
                else
                    angles[kind - 3] = value;
            }
            rotations[j] = eulerToQuaternion(angles, joint.axes);
            if (joint.translationSlot >= 0)
                translations[joint.translationSlot] = Eigen::Vector3d(position[0], position[1], position[2]);
        }
        for (int c = 0; c < plan.skippedChannels; ++c)
            readValue(p, end, index++, context);

        p = skipBlanks(p, end);
        if (!atLineEnd(p, end)) {
            const int64_t total = plan.valuesPerLine + countTokens(p, end);
            context.fail("frame " + std::to_string(frame) + " has " + std::to_string(total) +
                         " values, but the hierarchy declares " + std::to_string(plan.valuesPerLine) +
                         " channels (too many values on the line)");
        }
        if (p != end) {
            ++p;
            ++context.line;
        }
        rotations += jointCount;
        translations += translatedCount;

        const int done = frame - split.frame + 1;
        if (done % kCheckEvery == 0) {
            if (cancel.load(std::memory_order_relaxed))
                return false;
            if (progress && !progress(done))
                return false;
        }
    }
    return true;
}

}  // namespace kinema::intern
