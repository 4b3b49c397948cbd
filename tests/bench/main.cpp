// kinema-bench: every speed and memory target of the engine, measured beside
// its peers in the same run. `kinema-bench [read|analysis|edit|synthesis|posetree]` runs one group.

#include "benchsupport.h"

#include <runtime/processmemory.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

namespace kinema::bench {
int readChild(const std::string& mode, const std::string& path);
void runReadBench();
void runAnalysisBench();
void runEditBench();
void runRbfBench();
void runProjectionBench();
void runPoseTreeBench();
void runLayoutBench();
}  // namespace kinema::bench

int main(int argc, char** argv)
{
    using namespace kinema::bench;
    // As the programs it measures do.
    kinema::runtime::retainFreedMemory();
    try {
        if (argc == 4 && std::strcmp(argv[1], "--child-read") == 0)
            return readChild(argv[2], argv[3]);
        const std::string only = argc > 1 ? argv[1] : "";
        if (only.empty() || only == "read")
            runReadBench();
        if (only.empty() || only == "analysis")
            runAnalysisBench();
        if (only.empty() || only == "edit")
            runEditBench();
        if (only.empty() || only == "synthesis") {
            runRbfBench();
            runProjectionBench();
        }
        if (only.empty() || only == "posetree") {
            runLayoutBench();
            runPoseTreeBench();
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "kinema-bench: %s\n", e.what());
        return 1;
    }
    return 0;
}
