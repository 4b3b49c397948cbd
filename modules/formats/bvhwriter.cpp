#include "bvhwriter.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <vector>

namespace kinema {

namespace {

void appendShortest(std::string& out, double value)
{
    // The shortest text that reads back to the same double: offsets and the
    // frame time survive a round trip bit for bit.
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value == 0.0 ? 0.0 : value);
    out.append(buffer, result.ptr);
}

class FixedFormatter {
public:
    explicit FixedFormatter(int decimals)
        : m_decimals(std::clamp(decimals, 0, 17)), m_zero(0.5 * std::pow(10.0, -m_decimals))
    {
    }

    void append(std::string& out, double value) const
    {
        if (std::fabs(value) < m_zero)
            value = 0.0;  // no "-0.000000"
        char buffer[64];
        const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, m_decimals);
        out.append(buffer, result.ptr);
    }

private:
    int m_decimals;
    double m_zero;
};

// Joint names as single BVH tokens: other readers split names at blanks, and
// braces would end the block. Names made equal by that get a suffix, so the
// file still reads back (names are unique on reading).
std::vector<std::string> writtenNames(const Skeleton& skeleton)
{
    std::vector<std::string> names;
    std::set<std::string> taken;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        std::string name = skeleton.joint(j).name;
        for (char& c : name) {
            if (c == ' ' || c == '{' || c == '}' || static_cast<unsigned char>(c) < 0x20)
                c = '_';
        }
        if (name.empty())
            name = "joint" + std::to_string(j);
        const std::string base = name;
        for (int suffix = 2; !taken.insert(name).second; ++suffix)
            name = base + "_" + std::to_string(suffix);
        names.push_back(std::move(name));
    }
    return names;
}

// The channels each joint is written with: its own layout, except that a joint
// with no channels at all whose rotation still moves gets three rotation
// channels in its rotation order, so the motion is not silently dropped.
std::vector<std::vector<Channel>> writtenLayouts(const Motion& motion)
{
    const Skeleton& skeleton = motion.skeleton();
    std::vector<std::vector<Channel>> layouts(skeleton.jointCount());
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const Joint& joint = skeleton.joint(j);
        layouts[j] = joint.channels;
        if (!joint.channels.empty())
            continue;
        bool moves = false;
        for (int f = 0; f < motion.frameCount() && !moves; ++f)
            moves = angularDistance(motion.rotation(f, j), Eigen::Quaterniond::Identity()) > 1e-12;
        if (moves) {
            for (int axis : rotationAxes(joint.rotationOrder))
                layouts[j].push_back(static_cast<Channel>(static_cast<int>(Channel::Xrotation) + axis));
        }
    }
    return layouts;
}

void appendIndent(std::string& out, size_t depth)
{
    out.append(depth, '\t');
}

void appendOffset(std::string& out, size_t depth, const Eigen::Vector3d& offset)
{
    appendIndent(out, depth);
    out += "OFFSET";
    for (int i = 0; i < 3; ++i) {
        out += ' ';
        appendShortest(out, offset[i]);
    }
    out += '\n';
}

void appendHierarchy(std::string& out, const Skeleton& skeleton, const std::vector<std::vector<Channel>>& layouts)
{
    const int joints = skeleton.jointCount();
    const std::vector<std::string> names = writtenNames(skeleton);
    std::vector<std::vector<int>> children(joints);
    std::vector<std::vector<int>> endSites(joints);
    for (int j = 0; j < joints; ++j) {
        const int parent = skeleton.joint(j).parent;
        if (parent >= 0 && parent < j)
            children[parent].push_back(j);
    }
    for (int e = 0; e < skeleton.endSiteCount(); ++e) {
        const int parent = skeleton.endSites()[e].parent;
        if (parent >= 0 && parent < joints)
            endSites[parent].push_back(e);
    }

    out += "HIERARCHY\n";
    // Iterative depth-first walk: (joint, next child to visit). Parents come
    // before children in the skeleton, so this reproduces the joint order.
    std::vector<std::pair<int, size_t>> stack;
    for (int root = 0; root < joints; ++root) {
        const int parent = skeleton.joint(root).parent;
        if (parent >= 0 && parent < root)
            continue;
        stack.push_back({root, 0});
        bool opening = true;
        while (!stack.empty()) {
            auto& [joint, next] = stack.back();
            const size_t depth = stack.size() - 1;
            if (opening) {
                const Joint& j = skeleton.joint(joint);
                appendIndent(out, depth);
                out += depth == 0 ? "ROOT " : "JOINT ";
                out += names[joint];
                out += '\n';
                appendIndent(out, depth);
                out += "{\n";
                appendOffset(out, depth + 1, j.offset);
                appendIndent(out, depth + 1);
                out += "CHANNELS ";
                out += std::to_string(layouts[joint].size());
                for (Channel c : layouts[joint]) {
                    out += ' ';
                    out += channelName(c);
                }
                out += '\n';
                opening = false;
            }
            if (next < children[joint].size()) {
                const int child = children[joint][next++];
                stack.push_back({child, 0});
                opening = true;
                continue;
            }
            for (int e : endSites[joint]) {
                appendIndent(out, depth + 1);
                out += "End Site\n";
                appendIndent(out, depth + 1);
                out += "{\n";
                appendOffset(out, depth + 2, skeleton.endSites()[e].offset);
                appendIndent(out, depth + 1);
                out += "}\n";
            }
            appendIndent(out, depth);
            out += "}\n";
            stack.pop_back();
        }
    }
}

}  // namespace

std::string BvhWriter::toText(const Motion& motion, const Options& options)
{
    const Skeleton& skeleton = motion.skeleton();
    const auto layouts = writtenLayouts(motion);
    const FixedFormatter format(options.decimals);

    std::string out;
    size_t channels = 0;
    for (const auto& layout : layouts)
        channels += layout.size();
    out.reserve(4096 + static_cast<size_t>(motion.frameCount()) * channels * (std::clamp(options.decimals, 0, 17) + 6));

    appendHierarchy(out, skeleton, layouts);
    out += "MOTION\nFrames: ";
    out += std::to_string(motion.frameCount());
    out += "\nFrame Time: ";
    appendShortest(out, motion.frameTime());
    out += '\n';

    // Each joint's angles are unwrapped against its previous frame, so the
    // written curves have no 360-degree jumps (and no flips between the two
    // Euler solutions) that would make the file awkward to edit elsewhere.
    std::vector<Eigen::Vector3d> previous(skeleton.jointCount(), Eigen::Vector3d::Zero());
    for (int f = 0; f < motion.frameCount(); ++f) {
        bool first = true;
        for (int j = 0; j < skeleton.jointCount(); ++j) {
            const std::vector<Channel>& layout = layouts[j];
            if (layout.empty())
                continue;
            const Joint& joint = skeleton.joint(j);
            const bool rotates =
                std::any_of(layout.begin(), layout.end(), [](Channel c) { return !isPositionChannel(c); });
            Eigen::Vector3d angles = Eigen::Vector3d::Zero();
            if (rotates) {
                angles =
                    eulerFromQuaternion(motion.rotation(f, j), joint.rotationOrder, f > 0 ? &previous[j] : nullptr);
                previous[j] = angles;
            }
            const Eigen::Vector3d position = motion.localTranslation(f, j);
            for (Channel c : layout) {
                if (!first)
                    out += ' ';
                first = false;
                format.append(out, isPositionChannel(c) ? position[channelAxis(c)] : angles[channelAxis(c)]);
            }
        }
        out += '\n';
    }
    return out;
}

void BvhWriter::writeFile(const Motion& motion, const std::string& path, const Options& options)
{
    const std::string text = toText(motion, options);
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file)
        throw FormatError(FormatError::Kind::Io, path, 0,
                          std::string("cannot create the file: ") + std::strerror(errno));
    const size_t written = std::fwrite(text.data(), 1, text.size(), file);
    const int writeError = written == text.size() ? 0 : errno;
    if (std::fclose(file) != 0 && writeError == 0)
        throw FormatError(FormatError::Kind::Io, path, 0,
                          std::string("cannot write the file: ") + std::strerror(errno));
    if (writeError != 0 || written != text.size())
        throw FormatError(FormatError::Kind::Io, path, 0,
                          std::string("cannot write the file: ") + std::strerror(writeError ? writeError : EIO));
}

}  // namespace kinema
