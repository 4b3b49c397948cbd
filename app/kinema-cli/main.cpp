// kinema-cli: Kinema's motion engine without a window, for scripts, tests and
// batch work. Exit codes follow sysexits.h (see commands.h).

#include "commands.h"

#include <formats/formaterror.h>
#include <runtime/processmemory.h>

#include <QCoreApplication>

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
                      "Commands that read a clip refuse a BVH file that ends before the frames its\n"
                      "header declares; --allow-truncated reads its complete frames instead (the\n"
                      "count kept is said on stderr). A header that counts fewer frames than the\n"
                      "file holds is read whole, with a warning on stderr.\n"
                      "\n"
                      "apply runs edit techniques (plugins) on a clip, in the order given, and writes\n"
                      "the result (format by OUT's extension). Each operation is a JSON object naming\n"
                      "its technique and parameters, e.g.\n"
                      "  --op '{\"technique\": \"pose-propagation\", \"keyFrame\": 120, \"joint\": \"RightArm\",\n"
                      "        \"rotation\": [0, 0, -20]}'\n"
                      "--script reads them from an edit script (Edit > Save Edit Script in kinema):\n"
                      "  {\"format\": \"kinema-edit-script\", \"version\": 1, \"operations\": [...]}\n"
                      "or a bare array of operations. --verbose lists the plugins that were refused.\n"
                      "plugins lists the plugins found, loaded and refused, and why. Plugins are\n"
                      "searched in the build tree, the install tree, each folder of $KINEMA_PLUGIN_PATH\n"
                      "(separated by ':') and the user's data folder.\n"
                      "\n"
                      "posetree builds pose trees (JSON files): embed a clip as a control path, lay out\n"
                      "its key poses on a plane (keyframe), play a node or branch, edit a motion on a\n"
                      "new branch, split a node by k-means, suggest a place for a pose, or list nodes.\n"
                      "posetree apply runs tree edits as the window makes them, each an operation\n"
                      "  {\"technique\": \"posetree\", \"action\": \"add-node\", \"name\": \"arms\", \"parent\": 0}\n"
                      "(nodes by id or name, clip paths relative to TREE), and writes TREE2; the clips\n"
                      "\"bake\" makes are written as BVH files into the --baked folder.\n"
                      "\n"
                      "Exit codes: 0 ok, 64 usage (bad --op JSON included), 65 bad input (an unknown\n"
                      "technique, or one that refused its parameters, included), 74 I/O error.\n");
}

}  // namespace

int main(int argc, char** argv)
{
    kinema::runtime::retainFreedMemory();
    std::vector<std::string> args(argv + 1, argv + argc);
    // The plugin search path needs the executable's folder and the user's data
    // folder, named as the GUI names it, so both find the same plugins.
    QCoreApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("Kinema"));
    QCoreApplication::setApplicationName(QStringLiteral("kinema"));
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
        } catch (const ExitError& e) {
            std::cerr << "kinema-cli: " << e.what() << "\n";
            return e.code();
        } catch (const UsageError& e) {
            std::cerr << "kinema-cli " << command.name << ": " << e.what() << "\nusage: kinema-cli " << command.synopsis
                      << "\n";
            return kExitUsage;
        } catch (const FormatError& e) {
            std::cerr << "kinema-cli: " << e.what() << "\n";
            if (e.truncation() && e.truncation()->completeFrames > 0)
                std::cerr << "kinema-cli: --allow-truncated reads its " << e.truncation()->completeFrames
                          << " complete frames\n";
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
