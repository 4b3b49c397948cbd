// kinema-cli: Kinema's motion engine without a window, for scripts, tests and
// batch work. Exit codes follow sysexits.h (see commands.h).

#include "commands.h"

#include <formats/formaterror.h>

#include <cstdio>
#include <iostream>

using namespace kinema;
using namespace kinema::cli;

namespace {

void printUsage(std::FILE* out)
{
    std::fprintf(out, "usage: kinema-cli COMMAND [ARGS]\n\ncommands:\n");
    for (const Command& c : commands())
        std::fprintf(out, "  %s\n", c.synopsis);
    std::fprintf(out, "\nFrames are 0-based. --json prints one JSON object on stdout.\n"
                      "Commands on one clip take --roles MAP.json, a map from role to joint name\n"
                      "({\"left-hand\": \"LeftWrist\", ...}) that overrides the detected joint roles.\n"
                      "--method uniform gives evenly spaced key frames, the baseline to compare with.\n"
                      "Exit codes: 0 ok, 64 usage, 65 bad input, 74 I/O error.\n");
}

}  // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        printUsage(stderr);
        return kExitUsage;
    }
    if (args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
        printUsage(stdout);
        return kExitOk;
    }
    for (const Command& command : commands()) {
        if (args[0] != command.name)
            continue;
        try {
            CliArgs parsed({args.begin() + 1, args.end()}, command.valueOptions, command.flags);
            return command.run(parsed);
        } catch (const UsageError& e) {
            std::cerr << "kinema-cli " << command.name << ": " << e.what() << "\nusage: kinema-cli "
                      << command.synopsis << "\n";
            return kExitUsage;
        } catch (const FormatError& e) {
            std::cerr << "kinema-cli: " << e.what() << "\n";
            return e.kind() == FormatError::Kind::Io ? kExitIo : kExitBadInput;
        } catch (const std::bad_alloc&) {
            std::cerr << "kinema-cli: out of memory\n";
            return kExitBadInput;
        } catch (const std::exception& e) {
            std::cerr << "kinema-cli: " << e.what() << "\n";
            return kExitBadInput;
        }
    }
    std::cerr << "kinema-cli: unknown command '" << args[0] << "'\n";
    printUsage(stderr);
    return kExitUsage;
}
