// Reading the long clip: Kinema's BVH reader beside Assimp, a from_chars
// conversion of every number, and Blender's importer, each in its own process
// so peak memory is the whole process's.

#include "benchsupport.h"

#include <formats/bvhreader.h>

#include <assimp/cimport.h>
#include <assimp/scene.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace kinema::bench {

namespace {

using Clock = std::chrono::steady_clock;

void reportSeconds(Clock::time_point start)
{
    const std::chrono::duration<double> elapsed = Clock::now() - start;
    std::printf("%s%.6f\n", kSecondsMarker, elapsed.count());
}

const char* kBlenderScript = R"PY(
import builtins, sys, time
_open = builtins.open
def _open_without_u(file, mode='r', *args, **kwargs):
    return _open(file, mode.replace('U', ''), *args, **kwargs)
builtins.open = _open_without_u
import bpy
path = sys.argv[sys.argv.index('--') + 1]
start = time.perf_counter()
bpy.ops.import_anim.bvh(filepath=path)
print('bench-seconds %.6f' % (time.perf_counter() - start))
)PY";

bool haveBlender()
{
    return std::system("command -v blender >/dev/null 2>&1") == 0;
}

}  // namespace

int readChild(const std::string& mode, const std::string& path)
{
    const auto start = Clock::now();
    if (mode == "kinema") {
        const Motion motion = BvhReader::readFile(path);
        reportSeconds(start);
        std::printf("frames %d\n", motion.frameCount());
        return 0;
    }
    if (mode == "assimp") {
        const aiScene* scene = aiImportFile(path.c_str(), 0);
        reportSeconds(start);
        if (!scene)
            return 1;
        aiReleaseImport(scene);
        return 0;
    }
    if (mode == "fromchars") {
        std::ifstream in(path, std::ios::binary);
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        size_t pos = text.find("Frame Time:");
        pos = text.find('\n', pos);
        double sum = 0.0;
        const char* p = text.data() + pos;
        const char* end = text.data() + text.size();
        while (p < end) {
            while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n'))
                ++p;
            double v = 0.0;
            const auto result = std::from_chars(p, end, v);
            if (result.ec != std::errc())
                break;
            sum += v;
            p = result.ptr;
        }
        reportSeconds(start);
        std::printf("sum %g\n", sum);
        return 0;
    }
    return 64;
}

void runReadBench()
{
    const std::string path = longClipPath();
    printHeading("read the long clip (49,060 frames x 96 channels, 37 MB), whole process");
    const std::string self = selfExecutable();
    auto best = [&](const std::vector<std::string>& argv, int repeats) {
        ChildResult bestResult;
        for (int i = 0; i < repeats; ++i) {
            ChildResult r = runChild(argv);
            if (!r.ok)
                return r;
            if (!bestResult.ok || r.seconds < bestResult.seconds)
                bestResult = r;
        }
        return bestResult;
    };
    const ChildResult ours = best({self, "--child-read", "kinema", path}, 5);
    const ChildResult assimp = best({self, "--child-read", "assimp", path}, 3);
    const ChildResult fromChars = best({self, "--child-read", "fromchars", path}, 3);
    std::string peers = "Assimp 5.2 aiImportFile " + (assimp.ok ? seconds(assimp.seconds) + ", " +
                                                                     megabytes(assimp.peakMegabytes)
                                                               : std::string("failed"));
    peers += "; from_chars of every number " + seconds(fromChars.seconds);
    if (haveBlender()) {
        const std::string script = self + ".blender-import.py";
        std::ofstream(script) << kBlenderScript;
        const ChildResult blender =
            runChild({"blender", "-b", "--factory-startup", "--python", script, "--", path});
        peers += "; Blender 3.4 " + (blender.ok ? seconds(blender.seconds) + ", " + megabytes(blender.peakMegabytes)
                                                : std::string("failed"));
    } else {
        peers += "; Blender not installed (apt-get install blender)";
    }
    printRow(ours.ok ? BenchRow::atMost("read time", {ours.seconds, Unit::Seconds}, 0.15, peers)
                     : BenchRow::failed("read time", Unit::Seconds, 0.15, peers));
    printRow(ours.ok ? BenchRow::atMost("read peak memory", {ours.peakMegabytes, Unit::Megabytes}, 120.0)
                     : BenchRow::failed("read peak memory", Unit::Megabytes, 120.0));
}

}  // namespace kinema::bench
