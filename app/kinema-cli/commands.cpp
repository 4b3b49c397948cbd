#include "commands.h"

#include <formats/motionio.h>
#include <formats/rolemapfile.h>
#include <motion/jointroles.h>

#include <QJsonArray>
#include <QJsonDocument>

#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace kinema::cli {

const std::vector<Command>& commands()
{
    static const std::vector<Command> table = {
        {"info", "info FILE [--roles MAP.json] [--json]", {"roles"}, {"json", kAllowTruncated}, runInfo},
        {"convert",
         "convert IN OUT   (in: bvh fbx gltf glb dae; out: bvh gltf glb)",
         {},
         {kAllowTruncated},
         runConvert},
        {"keyposes",
         "keyposes FILE [--method features|simplify|cluster|uniform] [--ratio R | --count N | --tolerance T] [--json]",
         {"method", "ratio", "count", "tolerance", "roles"},
         {"json", kAllowTruncated},
         runKeyPoses},
        {"similar",
         "similar FILE --frame F [--threshold S] [--json]",
         {"frame", "threshold", "roles"},
         {"json", kAllowTruncated},
         runSimilar},
        {"intervals",
         "intervals FILE --from A --to B [--threshold S] [--json]",
         {"from", "to", "threshold", "roles"},
         {"json", kAllowTruncated},
         runIntervals},
        {"period",
         "period FILE --from A --to B [--part NAME] [--json]",
         {"from", "to", "part", "roles"},
         {"json", kAllowTruncated},
         runPeriod},
        {"timewarp",
         "timewarp FILE_A A0 A1 FILE_B B0 B1 [--band W] [--json]",
         {"band"},
         {"json", kAllowTruncated},
         runTimeWarp},
        {"apply",
         "apply IN (--op JSON [--op JSON ...] | --script FILE.json) -o OUT [--roles MAP.json] [--json] [--verbose]",
         {"op", "script", "output", "roles"},
         {"json", "verbose", kAllowTruncated},
         runApply},
        {"plugins", "plugins [--json]", {}, {"json"}, runPlugins},
        {"posetree",
         "posetree embed CLIP [--layout pca2|pca3|joint:NAME] [--from A --to B] -o TREE [--json]\n"
         "  posetree keyframe CLIP [--keys simplify|features|cluster] [--ratio R] [--layout spiral|projection|line]\n"
         "           [--projection force|mds|lamp|pca] [--metric positional|rotational]\n"
         "           [--in-between fitted|segment|lamp] -o TREE [--json]\n"
         "  posetree play TREE [--node ID] [--branch NAME] -o OUT.bvh [--json]\n"
         "  posetree edit TREE --node ID --mode interpolate|displace --from F0 --to F1 --frame F --pose CLIP2:FRAME2\n"
         "           [--at x,y[,z]] --branch NAME -o TREE2 [--json]\n"
         "  posetree split TREE --node ID --k K -o TREE2 [--json]\n"
         "  posetree suggest TREE --node ID --pose CLIP:FRAME [--json]\n"
         "  posetree info TREE [--json]\n"
         "  posetree apply TREE (--op JSON [--op JSON ...] | --script FILE.json) -o TREE2 [--baked FOLDER] [--json]",
         {"layout", "from", "to",    "output", "keys", "ratio", "projection", "metric", "in-between", "node",
          "branch", "mode", "frame", "pose",   "at",   "k",     "roles",      "op",     "script",     "baked"},
         {"json", kAllowTruncated},
         runPoseTree},
    };
    return table;
}

Motion readClip(const std::string& path, const CliArgs& args)
{
    std::vector<FormatWarning> warnings;
    MotionReadOptions options;
    options.allowTruncated = args.flag(kAllowTruncated);
    options.warnings = &warnings;
    Motion motion = readMotion(path, options);
    for (const FormatWarning& warning : warnings)
        std::fprintf(stderr, "kinema-cli: warning: %s\n", warning.text().c_str());
    return motion;
}

Motion loadMotion(const std::string& path, const CliArgs& args)
{
    Motion motion = readClip(path, args);
    // Roles drive features, body parts and the floor: a rig whose names and
    // structure defeat detection is fixed by naming its joints in a map.
    if (const auto roles = args.value("roles"))
        RoleMapFile::applyFile(motion.skeleton(), *roles);
    return motion;
}

void printJson(const QJsonObject& object)
{
    const QByteArray text = QJsonDocument(object).toJson(QJsonDocument::Compact);
    std::fwrite(text.constData(), 1, text.size(), stdout);
    std::fputc('\n', stdout);
}

int frameArgument(const CliArgs& args, const std::string& name, const Motion& motion, const char* what)
{
    const auto frame = args.integer(name);
    if (!frame)
        throw UsageError(std::string("missing --") + name + " (" + what + ")");
    if (*frame < 0 || *frame >= motion.frameCount())
        throw UsageError("--" + name + " " + std::to_string(*frame) + " is outside the clip (frames 0.." +
                         std::to_string(motion.frameCount() - 1) + ")");
    return *frame;
}

Progress::Progress(std::string label) : m_label(std::move(label)), m_enabled(isatty(STDERR_FILENO) == 1) {}

Progress::~Progress()
{
    if (m_enabled && m_lastPercent >= 0)
        std::fprintf(stderr, "\r%s: done%*s\n", m_label.c_str(), 4, "");
}

std::function<bool(double)> Progress::callback()
{
    if (!m_enabled)
        return {};
    return [this](double fraction) {
        const int percent = static_cast<int>(fraction * 100.0);
        if (percent != m_lastPercent) {
            m_lastPercent = percent;
            std::fprintf(stderr, "\r%s: %3d%%", m_label.c_str(), percent);
            std::fflush(stderr);
        }
        return true;
    };
}

int runInfo(const CliArgs& args)
{
    args.expectPositionals(1, 1);
    const std::string path = args.positional(0, "FILE");
    const Motion motion = loadMotion(path, args);
    const Skeleton& skeleton = motion.skeleton();

    QJsonArray names;
    for (const Joint& joint : skeleton.joints())
        names.append(QString::fromStdString(joint.name));
    const QString root = skeleton.jointCount() > 0 ? QString::fromStdString(skeleton.joint(0).name) : QString();

    if (args.flag("json")) {
        printJson(QJsonObject{
            {"format", QString::fromStdString(formatName(path))},
            {"joints", skeleton.jointCount()},
            {"endSites", skeleton.endSiteCount()},
            {"frames", motion.frameCount()},
            {"frameTime", motion.frameTime()},
            {"channels", skeleton.channelCount()},
            {"root", root},
            {"height", skeleton.height()},
            {"jointNames", names},
        });
        return kExitOk;
    }
    std::printf("file        %s\n", path.c_str());
    std::printf("format      %s\n", formatName(path).c_str());
    std::printf("joints      %d (+%d end sites), root %s\n", skeleton.jointCount(), skeleton.endSiteCount(),
                root.toStdString().c_str());
    std::printf("channels    %d per frame\n", skeleton.channelCount());
    std::printf("frames      %d at %.6g s (%.2f fps), %.2f s\n", motion.frameCount(), motion.frameTime(),
                motion.frameTime() > 0 ? 1.0 / motion.frameTime() : 0.0, motion.duration());
    std::printf("height      %.4g (largest extent of the rest pose)\n", skeleton.height());
    std::string found, missing;
    for (int r = 0; r < kJointRoleCount; ++r) {
        const auto role = static_cast<JointRole>(r);
        const int joint = skeleton.roleJoint(role);
        if (joint >= 0)
            found.append("  ").append(jointRoleName(role)).append("=").append(skeleton.joint(joint).name).append("\n");
        else
            missing.append(" ").append(jointRoleName(role));
    }
    std::printf("roles\n%s", found.c_str());
    if (!missing.empty())
        std::printf("not found  %s\n", missing.c_str());
    return kExitOk;
}

int runConvert(const CliArgs& args)
{
    args.expectPositionals(2, 2);
    const std::string in = args.positional(0, "IN");
    const std::string out = args.positional(1, "OUT");
    auto list = [](const std::vector<std::string>& formats) {
        std::string text;
        for (const auto& f : formats)
            text.append(text.empty() ? "" : " ").append(f);
        return text;
    };
    if (!canReadMotion(in))
        throw UsageError("cannot read '" + in + "': the input formats are " + list(readableFormats()));
    if (!canWriteMotion(out))
        throw UsageError("cannot write '" + out + "': the output formats are " + list(writableFormats()));
    const Motion motion = readClip(in, args);
    writeMotion(motion, out);
    return kExitOk;
}

}  // namespace kinema::cli
