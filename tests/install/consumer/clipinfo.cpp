// Prints a BVH clip's frame count through an installed Kinema: what a
// program built against the package does (tests/install configures it).
#include <formats/bvhreader.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: consumer_clipinfo FILE.bvh\n");
        return 64;
    }
    try {
        const kinema::Motion motion = kinema::BvhReader::readFile(argv[1]);
        std::printf("%d frames\n", motion.frameCount());
    } catch (const std::exception& error) {
        std::fprintf(stderr, "consumer_clipinfo: %s\n", error.what());
        return 65;
    }
    return 0;
}
