// libFuzzer target for the BVH reader, also linked into the ctest replay of
// tests/fuzz/seeds and tests/fuzz/regressions (replay.cpp).
//
// Contract under test: any input either reads or throws FormatError; nothing
// else escapes, nothing crashes, and what was read is finite and survives a
// write -> read round trip.
#include <formats/bvhreader.h>
#include <formats/bvhwriter.h>
#include <motion/forwardkinematics.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace {

[[noreturn]] void bug(const char* what)
{
    std::fprintf(stderr, "fuzz_bvhreader: %s\n", what);
    std::abort();
}

void check(const kinema::Motion& motion)
{
    for (const Eigen::Quaterniond& q : motion.rotations()) {
        if (!std::isfinite(q.w()) || std::abs(q.norm() - 1.0) > 1e-9)
            bug("a rotation is not a finite unit quaternion");
    }
    if (motion.frameCount() > 0) {
        for (const Eigen::Vector3d& p : kinema::forwardKinematics(motion, 0)) {
            if (!p.allFinite())
                bug("forward kinematics of frame 0 is not finite");
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    kinema::Motion motion;
    try {
        motion = kinema::BvhReader::readText(text, "fuzz.bvh");
    } catch (const kinema::FormatError& refused) {
        // Refused with a message: the expected outcome for most inputs. Files
        // with several skeletons get a second chance with the option for them.
        if (refused.reason().find("firstRootOnly") == std::string::npos)
            return 0;
        try {
            kinema::BvhReader::Options options;
            options.firstRootOnly = true;
            motion = kinema::BvhReader::readText(text, "fuzz.bvh", options);
        } catch (const kinema::FormatError&) {
            return 0;
        }
    }
    check(motion);

    const std::string written = kinema::BvhWriter::toText(motion);
    try {
        const kinema::Motion copy = kinema::BvhReader::readText(written, "rewritten.bvh");
        if (copy.jointCount() != motion.jointCount() || copy.frameCount() != motion.frameCount() ||
            copy.skeleton().endSiteCount() != motion.skeleton().endSiteCount())
            bug("the rewritten file has another shape");
    } catch (const kinema::FormatError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        bug("the writer's output does not read back");
    }
    return 0;
}
