#include "benchsupport.h"

#include <testpaths.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace kinema::bench {

ChildResult runChild(const std::vector<std::string>& argv)
{
    ChildResult result;
    int pipeFds[2];
    if (pipe(pipeFds) != 0)
        return result;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipeFds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, pipeFds[0]);
    std::vector<char*> args;
    for (const auto& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(pipeFds[1]);
    if (rc != 0) {
        close(pipeFds[0]);
        return result;
    }
    char buffer[4096];
    ssize_t n;
    while ((n = read(pipeFds[0], buffer, sizeof buffer)) > 0)
        result.output.append(buffer, static_cast<size_t>(n));
    close(pipeFds[0]);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    result.peakMegabytes = usage.ru_maxrss / 1024.0;
    std::string last;
    std::istringstream lines(result.output);
    for (std::string line; std::getline(lines, line);)
        if (line.rfind(kSecondsMarker, 0) == 0)
            last = line.substr(std::string(kSecondsMarker).size());
    try {
        result.seconds = std::stod(last);
        result.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    } catch (const std::exception&) {
        result.ok = false;
    }
    return result;
}

double bestOf(int repeats, const std::function<void()>& work)
{
    double best = 1e300;
    for (int i = 0; i < repeats; ++i) {
        const auto start = std::chrono::steady_clock::now();
        work();
        const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
        best = std::min(best, elapsed.count());
    }
    return best;
}

std::string selfExecutable()
{
    char path[4096];
    const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
    if (n <= 0)
        throw std::runtime_error("cannot find the bench executable");
    return std::string(path, static_cast<size_t>(n));
}

std::string dataPath(const std::string& relative)
{
    return test::dataDir() + "/" + relative;
}

std::string longClipPath()
{
    const std::string exe = selfExecutable();
    const std::string path = exe.substr(0, exe.rfind('/')) + "/long_basketball_x10.bvh";
    if (std::ifstream(path).good())
        return path;
    std::ifstream in(dataPath("mocap/long_basketball_cmu_06_13.bvh"), std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t motion = text.find("MOTION");
    const size_t framesLine = text.find("Frames:", motion);
    const size_t frameTimeLine = text.find("Frame Time:", framesLine);
    const size_t dataStart = text.find('\n', frameTimeLine) + 1;
    const int frames = std::stoi(text.substr(framesLine + 7));
    std::string data = text.substr(dataStart);
    if (!data.empty() && data.back() != '\n')
        data += "\r\n";
    std::ofstream out(path, std::ios::binary);
    out << text.substr(0, framesLine) << "Frames: " << frames * 10 << "\r\n"
        << text.substr(frameTimeLine, dataStart - frameTimeLine);
    for (int i = 0; i < 10; ++i)
        out << data;
    return path;
}

}  // namespace kinema::bench
