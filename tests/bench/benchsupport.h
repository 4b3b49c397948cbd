#pragma once

#include "benchrow.h"

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace kinema::bench {

// What one child process measured: the wall time it reports for the work
// itself and the peak resident memory of the whole process.
struct ChildResult {
    bool ok = false;
    double seconds = 0.0;
    double peakMegabytes = 0.0;
    std::string output;  // the child's stdout
};

// A child reports the seconds of its timed work on a stdout line starting with
// this marker; other output (Blender's chatter) is ignored.
inline constexpr const char* kSecondsMarker = "bench-seconds ";

// Runs `argv` as a child process. Peak memory comes from wait4's rusage.
ChildResult runChild(const std::vector<std::string>& argv);

// Best of `repeats` runs of `work`, in seconds: the least disturbed figure on a
// shared machine.
double bestOf(int repeats, const std::function<void()>& work);

std::string selfExecutable();
std::string dataPath(const std::string& relative);
// The bench's long clip: the CMU 06_13 basketball clip repeated ten times
// (49,060 frames), written once into the build tree.
std::string longClipPath();

}  // namespace kinema::bench
