#pragma once

#include "cliargs.h"

#include <motion/motion.h>

#include <QJsonArray>
#include <QJsonObject>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace kinema::cli {

// sysexits.h values, which scripts around the tool rely on.
enum ExitCode { kExitOk = 0, kExitUsage = 64, kExitBadInput = 65, kExitIo = 74 };

// A failure with its own exit code and a message that says everything (the
// input's name included); main() prints it as is.
class ExitError : public std::runtime_error {
public:
    ExitError(ExitCode code, const std::string& message) : std::runtime_error(message), m_code(code) {}
    ExitCode code() const { return m_code; }

private:
    ExitCode m_code;
};

struct Command {
    const char* name;
    const char* synopsis;
    std::set<std::string> valueOptions;
    std::set<std::string> flags;
    std::function<int(const CliArgs&)> run;
};

const std::vector<Command>& commands();

// Shared by the commands.
// Reads a clip as --allow-truncated says, printing the reader's warnings on
// stderr; loadMotion also applies the --roles map when the command was given one.
Motion readClip(const std::string& path, const CliArgs& args);
Motion loadMotion(const std::string& path, const CliArgs& args);
// The switch every command that reads a clip takes.
inline constexpr const char* kAllowTruncated = "allow-truncated";
void printJson(const QJsonObject& object);
int frameArgument(const CliArgs& args, const std::string& name, const Motion& motion, const char* what);

// Prints "label: 42%" on stderr while work runs, only when stderr is a terminal.
class Progress {
public:
    explicit Progress(std::string label);
    ~Progress();
    std::function<bool(double)> callback();

private:
    std::string m_label;
    bool m_enabled;
    int m_lastPercent = -1;
};

int runInfo(const CliArgs& args);
int runConvert(const CliArgs& args);
int runKeyPoses(const CliArgs& args);
int runSimilar(const CliArgs& args);
int runIntervals(const CliArgs& args);
int runPeriod(const CliArgs& args);
int runTimeWarp(const CliArgs& args);
int runApply(const CliArgs& args);
// The operations of --op (repeatable) or --script FILE, as apply reads them.
QJsonArray readOperations(const CliArgs& args);
int runPlugins(const CliArgs& args);
int runPoseTree(const CliArgs& args);

}  // namespace kinema::cli
