#include "bvhreader.h"

#include "intern/bvhframes.h"
#include "intern/bvhlexer.h"
#include "intern/decimal.h"
#include "intern/mappedfile.h"

#include <runtime/parallel.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <thread>
#include <unordered_map>

namespace kinema {

namespace {

using intern::BvhLexer;
using intern::quoted;
using Token = BvhLexer::Token;

constexpr double kMaxMagnitude = 1e12;
// Chunks of the frame data below this size are not worth handing to a
// thread; more chunks than this only add scheduling.
constexpr size_t kBytesPerChunk = size_t(1) << 19;
constexpr int kMaxChunks = 64;
// Storage allowed per byte of input, on top of a fixed allowance. Real clips
// need one to four bytes of frames per byte of text; a tiny file that declares
// thousands of channel-less joints and thousands of one-value lines would
// otherwise ask for gigabytes.
constexpr size_t kStoragePerInputByte = 32;
constexpr size_t kStorageAllowance = size_t(64) << 20;

bool equalsNoCase(std::string_view a, std::string_view b)
{
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

bool startsWithNoCase(std::string_view text, std::string_view prefix)
{
    return text.size() >= prefix.size() && equalsNoCase(text.substr(0, prefix.size()), prefix);
}

// Control bytes near the start mean a binary file (or UTF-16): say so rather
// than complain about the first "token". Returns the 1-based line of the
// first such byte, or 0.
int binaryLine(std::string_view text, unsigned char& byte)
{
    int line = 1;
    for (char c : text.substr(0, 512)) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n')
            ++line;
        else if (u < 0x20 && c != '\r' && c != '\t' && c != '\f' && c != '\v') {
            byte = u;
            return line;
        }
    }
    return 0;
}

// Splits "value trailing words" into the value and a complaint about the rest.
std::string_view firstWord(std::string_view text, std::string_view& rest)
{
    const size_t end = std::min(text.find_first_of(" \t\r"), text.size());
    rest = text.substr(end);
    const size_t next = rest.find_first_not_of(" \t\r");
    rest = next == std::string_view::npos ? std::string_view() : rest.substr(next);
    return text.substr(0, end);
}

struct Hierarchy {
    std::vector<Joint> joints;  // every ROOT's joints, parent-first
    std::vector<EndSite> endSites;
    int keptJoints = 0;
    int keptEndSites = 0;
    int keptChannels = 0;
    int totalChannels = 0;
};

struct MotionHeader {
    int64_t frames = 0;
    int framesLine = 0;
    double frameTime = 0.0;
    const char* data = nullptr;  // start of the line after Frame Time:
    int dataLine = 0;
};

class HeaderParser {
public:
    HeaderParser(std::string_view text, const std::string& name, const BvhReader::Options& options)
        : m_lexer(text), m_name(name), m_options(options)
    {
    }

    Hierarchy& hierarchy() { return m_hierarchy; }

    // Returns the line of the MOTION keyword that ends the hierarchy.
    int parseHierarchy()
    {
        const Token first = m_lexer.next();
        if (!equalsNoCase(first.text, "HIERARCHY"))
            fail(first.line, "expected HIERARCHY at the start of a BVH file, found " + quoted(first.text));
        Token token = m_lexer.next();
        if (!equalsNoCase(token.text, "ROOT"))
            fail(token.line, token.atEnd() ? "the file ends before its ROOT joint"
                                           : "expected ROOT after HIERARCHY, found " + quoted(token.text));
        int roots = 0;
        for (;;) {
            if (roots == 1 && !m_options.firstRootOnly)
                fail(token.line, "a second ROOT hierarchy: this file holds several skeletons, which is not "
                                 "supported (BvhReader::Options::firstRootOnly reads the first one)");
            parseRoot(token, roots == 0);
            ++roots;
            token = m_lexer.next();
            if (equalsNoCase(token.text, "MOTION"))
                return token.line;
            if (token.atEnd())
                fail(token.line, "the file ends after the hierarchy: the MOTION section is missing");
            if (token.text == "}")
                fail(token.line, "a '}' without a matching '{' after the hierarchy");
            if (!equalsNoCase(token.text, "ROOT"))
                fail(token.line, "expected ROOT or MOTION after the hierarchy, found " + quoted(token.text));
        }
    }

    MotionHeader parseMotionHeader(int motionLine)
    {
        MotionHeader header;
        if (!m_lexer.finishLine())
            fail(m_lexer.line(), "unexpected text after MOTION");

        Token line = m_lexer.nextLine();
        std::string_view rest = line.text;
        if (line.atEnd())
            fail(line.line, "the file ends after MOTION: the Frames: line is missing");
        if (!startsWithNoCase(rest, "Frames") || !takeColon(rest.substr(6), rest))
            fail(line.line, "expected 'Frames: <count>' after MOTION (line " + std::to_string(motionLine) +
                                "), found " + quoted(line.text));
        std::string_view trailing;
        header.frames = parseCount(firstWord(rest, trailing), line.line);
        header.framesLine = line.line;
        if (!trailing.empty())
            fail(line.line, "unexpected " + quoted(trailing) + " after the frame count");
        if (!m_lexer.finishLine())
            fail(line.line, "unexpected text after the frame count");

        line = m_lexer.nextLine();
        rest = line.text;
        if (line.atEnd())
            fail(line.line, "the file ends after Frames: the 'Frame Time:' line is missing");
        bool ok = startsWithNoCase(rest, "Frame");
        if (ok) {
            rest.remove_prefix(5);
            const size_t blanks = std::min(rest.find_first_not_of(" \t"), rest.size());
            rest.remove_prefix(blanks);
            ok = startsWithNoCase(rest, "Time") && takeColon(rest.substr(4), rest);
        }
        if (!ok)
            fail(line.line, "expected 'Frame Time: <seconds>' after Frames:, found " + quoted(line.text));
        const std::string_view value = firstWord(rest, trailing);
        const char* p = value.data();
        double seconds = 0.0;
        if (intern::parseDecimal(p, value.data() + value.size(), seconds) != intern::DecimalStatus::Ok ||
            p != value.data() + value.size() || !(seconds > 0.0) || seconds > kMaxMagnitude)
            fail(line.line, "Frame Time must be a positive number of seconds, found " + quoted(value));
        header.frameTime = seconds;
        if (!trailing.empty())
            fail(line.line, "unexpected " + quoted(trailing) + " after the frame time");
        if (!m_lexer.finishLine())
            fail(line.line, "unexpected text after the frame time");
        header.data = m_lexer.position();
        header.dataLine = m_lexer.line();
        return header;
    }

    [[noreturn]] void fail(int line, const std::string& what) const
    {
        throw FormatError(FormatError::Kind::BadInput, m_name, line, what);
    }

private:
    struct Open {
        int joint;
        int line;
        bool hasOffset = false;
        bool hasChannels = false;
        bool hasChildren = false;
    };

    // The iterative hierarchy parser: an explicit stack, so deep nesting costs
    // memory bounded by kMaxDepth, never the call stack.
    void parseRoot(const Token& rootToken, bool kept)
    {
        std::vector<Open> stack;
        beginJoint(stack, rootToken, -1, kept);
        while (!stack.empty()) {
            Open& open = stack.back();
            const Token token = m_lexer.next();
            const std::string jointName = quoted(m_hierarchy.joints[open.joint].name);
            if (token.atEnd())
                fail(token.line, "the file ends inside joint " + jointName + " (its '{' on line " +
                                     std::to_string(open.line) + " has no matching '}')");
            if (equalsNoCase(token.text, "OFFSET")) {
                if (open.hasOffset)
                    fail(token.line, "a second OFFSET in joint " + jointName);
                m_hierarchy.joints[open.joint].offset = parseOffset(token);
                open.hasOffset = true;
            } else if (equalsNoCase(token.text, "CHANNELS")) {
                if (open.hasChannels)
                    fail(token.line, "a second CHANNELS line in joint " + jointName);
                if (open.hasChildren)
                    fail(token.line, "CHANNELS of joint " + jointName + " must come before its child joints");
                parseChannels(token, open.joint, kept);
                open.hasChannels = true;
            } else if (equalsNoCase(token.text, "JOINT")) {
                requireOffsetAndChannels(open, token.line);
                open.hasChildren = true;
                if (stack.size() >= static_cast<size_t>(BvhReader::kMaxDepth))
                    fail(token.line, "joints nested deeper than " + std::to_string(BvhReader::kMaxDepth) + " levels");
                beginJoint(stack, token, open.joint, kept);
            } else if (equalsNoCase(token.text, "End")) {
                requireOffsetAndChannels(open, token.line);
                open.hasChildren = true;
                parseEndSite(token, open.joint, kept);
            } else if (token.text == "}") {
                requireOffsetAndChannels(open, token.line);
                stack.pop_back();
            } else if (equalsNoCase(token.text, "MOTION") || equalsNoCase(token.text, "ROOT")) {
                fail(token.line, quoted(token.text) + " inside joint " + jointName +
                                     ": a '}' is missing (the '{' on line " + std::to_string(open.line) +
                                     " is not closed)");
            } else {
                fail(token.line, "unexpected " + quoted(token.text) + " in joint " + jointName +
                                     " (expected OFFSET, CHANNELS, JOINT, End Site or '}')");
            }
        }
    }

    void beginJoint(std::vector<Open>& stack, const Token& keyword, int parent, bool kept)
    {
        const Token name = m_lexer.restOfLine();
        const std::string kind = parent < 0 ? "ROOT" : "JOINT";
        if (name.text.empty())
            fail(keyword.line, kind + " without a name");
        if (kept) {
            const auto [it, inserted] = m_names.emplace(name.text, keyword.line);
            if (!inserted)
                fail(keyword.line, "duplicate joint name " + quoted(name.text) + " (also on line " +
                                       std::to_string(it->second) + "); joint names must be unique");
        }
        expectOpenBrace(kind + " " + quoted(name.text));
        Joint joint;
        joint.name = std::string(name.text);
        joint.parent = parent;
        m_hierarchy.joints.push_back(std::move(joint));
        const int index = static_cast<int>(m_hierarchy.joints.size()) - 1;
        if (kept)
            m_hierarchy.keptJoints = index + 1;
        stack.push_back(Open{index, keyword.line});
    }

    void expectOpenBrace(const std::string& what)
    {
        const Token brace = m_lexer.next();
        if (brace.text != "{")
            fail(brace.line, brace.atEnd() ? "the file ends after " + what + ": '{' expected"
                                           : "expected '{' after " + what + ", found " + quoted(brace.text));
    }

    void requireOffsetAndChannels(const Open& open, int line) const
    {
        const std::string name = quoted(m_hierarchy.joints[open.joint].name);
        if (!open.hasOffset)
            fail(line, "joint " + name + " has no OFFSET");
        if (!open.hasChannels)
            fail(line, "joint " + name + " has no CHANNELS line");
    }

    Eigen::Vector3d parseOffset(const Token& keyword)
    {
        Eigen::Vector3d offset;
        for (int i = 0; i < 3; ++i) {
            const Token token = m_lexer.peek();
            if (token.atEnd() || token.line != keyword.line)
                fail(keyword.line, "OFFSET has " + std::to_string(i) + " numbers, needs 3");
            m_lexer.next();
            offset[i] = parseNumber(token, "OFFSET");
        }
        const Token extra = m_lexer.peek();
        if (!extra.atEnd() && extra.line == keyword.line && extra.text != "}")
            fail(keyword.line, "OFFSET has more than 3 numbers (" + quoted(extra.text) + " follows)");
        return offset;
    }

    double parseNumber(const Token& token, const char* what) const
    {
        const char* p = token.text.data();
        const char* end = p + token.text.size();
        double value = 0.0;
        const auto status = intern::parseDecimal(p, end, value);
        if (status == intern::DecimalStatus::OutOfRange ||
            (status == intern::DecimalStatus::Ok && !(std::fabs(value) <= kMaxMagnitude)))
            fail(token.line, std::string("number out of range ") + quoted(token.text) + " in " + what);
        if (status != intern::DecimalStatus::Ok || p != end)
            fail(token.line, std::string("bad number ") + quoted(token.text) + " in " + what);
        return value;
    }

    void parseChannels(const Token& keyword, int jointIndex, bool kept)
    {
        Joint& joint = m_hierarchy.joints[jointIndex];
        const Token countToken = m_lexer.next();
        int count = -1;
        if (countToken.line == keyword.line && !countToken.text.empty() && countToken.text.size() <= 2 &&
            std::all_of(countToken.text.begin(), countToken.text.end(), [](char c) { return c >= '0' && c <= '9'; }))
            count = std::stoi(std::string(countToken.text));
        if (count < 0 || count > 6)
            fail(keyword.line, "CHANNELS needs a count from 0 to 6, found " +
                                   (countToken.line == keyword.line ? quoted(countToken.text) : "nothing"));
        for (int i = 0;; ++i) {
            const Token token = m_lexer.peek();
            const bool onLine = !token.atEnd() && token.line == keyword.line && token.text != "{" && token.text != "}";
            if (!onLine) {
                if (i < count)
                    fail(keyword.line, "CHANNELS says " + std::to_string(count) + " but lists " + std::to_string(i) +
                                           " channel names");
                break;
            }
            if (i >= count)
                fail(keyword.line, "CHANNELS says " + std::to_string(count) + " but lists more channel names (" +
                                       quoted(token.text) + " is one too many)");
            m_lexer.next();
            std::optional<Channel> channel = channelByName(token.text);
            if (!channel)
                fail(token.line, "unknown channel name " + quoted(token.text) +
                                     " (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation)");
            if (std::find(joint.channels.begin(), joint.channels.end(), *channel) != joint.channels.end())
                fail(token.line, "channel " + quoted(token.text) + " is listed twice for joint " + quoted(joint.name));
            joint.channels.push_back(*channel);
        }
        m_hierarchy.totalChannels += count;
        if (kept)
            m_hierarchy.keptChannels += count;
    }

    static std::optional<Channel> channelByName(std::string_view name)
    {
        for (int c = 0; c < 6; ++c) {
            if (equalsNoCase(name, channelName(static_cast<Channel>(c))))
                return static_cast<Channel>(c);
        }
        return std::nullopt;
    }

    void parseEndSite(const Token& keyword, int parent, bool kept)
    {
        const Token site = m_lexer.next();
        if (!equalsNoCase(site.text, "Site"))
            fail(site.line, "expected 'End Site', found 'End' followed by " + quoted(site.text));
        expectOpenBrace("End Site");
        Token token = m_lexer.next();
        if (!equalsNoCase(token.text, "OFFSET"))
            fail(token.line, token.atEnd() ? "the file ends inside an End Site"
                                           : "expected OFFSET in End Site, found " + quoted(token.text));
        EndSite endSite;
        endSite.parent = parent;
        endSite.offset = parseOffset(token);
        token = m_lexer.next();
        if (token.text != "}")
            fail(token.line, token.atEnd() ? "the file ends inside the End Site of line " + std::to_string(keyword.line)
                                           : "expected '}' to close the End Site of line " +
                                                 std::to_string(keyword.line) + ", found " + quoted(token.text));
        m_hierarchy.endSites.push_back(endSite);
        if (kept)
            m_hierarchy.keptEndSites = static_cast<int>(m_hierarchy.endSites.size());
    }

    // "Frames:" and "Frame Time:" allow blanks before the colon.
    static bool takeColon(std::string_view afterKeyword, std::string_view& rest)
    {
        const size_t colon = afterKeyword.find_first_not_of(" \t");
        if (colon == std::string_view::npos || afterKeyword[colon] != ':')
            return false;
        rest = afterKeyword.substr(colon + 1);
        const size_t value = rest.find_first_not_of(" \t");
        rest = value == std::string_view::npos ? std::string_view() : rest.substr(value);
        return true;
    }

    int64_t parseCount(std::string_view digits, int line) const
    {
        if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
            fail(line, "Frames: must be a whole number of frames, found " + quoted(digits));
        int64_t value = 0;
        for (char c : digits) {
            value = value * 10 + (c - '0');
            if (value > (int64_t(1) << 53))
                fail(line, "Frames: " + quoted(digits) + " is far more frames than any file can hold");
        }
        return value;
    }

    BvhLexer m_lexer;
    const std::string& m_name;
    const BvhReader::Options& m_options;
    Hierarchy m_hierarchy;
    std::unordered_map<std::string_view, int> m_names;
};

// Builds the skeleton of the kept ROOT and the per-joint plan the frame loop follows.
void buildSkeleton(const Hierarchy& hierarchy, Skeleton& skeleton, intern::FramePlan& plan)
{
    for (int j = 0; j < hierarchy.keptJoints; ++j)
        skeleton.addJoint(hierarchy.joints[j]);
    for (int e = 0; e < hierarchy.keptEndSites; ++e)
        skeleton.addEndSite(hierarchy.endSites[e]);
    plan.joints.resize(hierarchy.keptJoints);
    for (int j = 0; j < hierarchy.keptJoints; ++j) {
        const Joint& joint = skeleton.joint(j);
        intern::JointPlan& jp = plan.joints[j];
        jp.channelCount = static_cast<unsigned char>(joint.channels.size());
        for (size_t c = 0; c < joint.channels.size(); ++c) {
            const Channel channel = joint.channels[c];
            jp.channels[c] = static_cast<unsigned char>(isPositionChannel(channel) ? channelAxis(channel)
                                                                                   : 3 + channelAxis(channel));
        }
        jp.axes = rotationAxes(joint.rotationOrder);
        jp.translationSlot = joint.translationSlot;
        jp.offset = joint.offset;
    }
    plan.skippedChannels = hierarchy.totalChannels - hierarchy.keptChannels;
    plan.valuesPerLine = hierarchy.totalChannels;
}

// Chunks follow the data's size only; the threads that parse them do not
// change where they start.
int chunkCount(size_t dataBytes)
{
    return static_cast<int>(std::clamp<size_t>(dataBytes / kBytesPerChunk, 1, kMaxChunks));
}

// Parses the frame lines, chunk by chunk on the runtime's threads. A failing
// chunk stops only the chunks after it, so the error reported is always the
// first one in the file. Progress counts the frames of every chunk and is
// reported from the chunks that run on the calling thread, as Options says.
void parseAllFrames(const intern::FramePlan& plan, const intern::FrameLines& lines, int frames, const char* dataEnd,
                    Motion& motion, const std::string& name, const BvhReader::Options& options)
{
    const int chunks = static_cast<int>(lines.splits.size());
    if (frames == 0 || chunks == 0)
        return;
    auto stop = std::make_unique<std::atomic<bool>[]>(chunks);
    std::vector<std::exception_ptr> errors(chunks);
    auto endOf = [&](int k) { return k + 1 < chunks ? std::min(lines.splits[k + 1].frame, frames) : frames; };
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<long> framesDone{0};
    std::atomic<bool> cancelled{false};
    runtime::runTasks(chunks, [&](long chunk) {
        const int k = static_cast<int>(chunk);
        const int begin = lines.splits[k].frame;
        if (begin >= frames)
            return;
        int counted = 0;
        std::function<bool(int)> progress;
        if (options.progress) {
            progress = [&](int done) {
                framesDone += done - counted;
                counted = done;
                if (std::this_thread::get_id() != caller || cancelled.load(std::memory_order_relaxed))
                    return true;
                if (options.progress(std::min(1.0, static_cast<double>(framesDone.load()) / frames)))
                    return true;
                cancelled = true;
                for (int other = 0; other < chunks; ++other)
                    stop[other].store(true, std::memory_order_relaxed);
                return false;
            };
        }
        try {
            intern::parseFrames(plan, lines.splits[k], endOf(k), dataEnd, motion, name, stop[k], progress);
        } catch (...) {
            errors[k] = std::current_exception();
            for (int later = k + 1; later < chunks; ++later)
                stop[later].store(true, std::memory_order_relaxed);
        }
    });
    for (const std::exception_ptr& error : errors) {
        if (error)
            std::rethrow_exception(error);
    }
    if (cancelled)
        throw FormatError(FormatError::Kind::Cancelled, name, 0, "reading was cancelled");
}

}  // namespace

Motion BvhReader::readFile(const std::string& path, const Options& options)
{
    const intern::MappedFile file(path);
    return readText(file.text(), path, options);
}

Motion BvhReader::readText(std::string_view text, const std::string& name, const Options& options)
{

    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);  // a UTF-8 byte order mark
    if (text.find_first_not_of(" \t\r\n\f\v") == std::string_view::npos)
        throw FormatError(FormatError::Kind::BadInput, name, 0, "the file is empty");
    unsigned char byte = 0;
    if (const int line = binaryLine(text, byte)) {
        static constexpr char kHex[] = "0123456789abcdef";
        throw FormatError(FormatError::Kind::BadInput, name, line,
                          std::string("binary data (byte 0x") + kHex[byte >> 4] + kHex[byte & 15] +
                              "), not a BVH text file");
    }

    HeaderParser parser(text, name, options);
    const int motionLine = parser.parseHierarchy();
    const MotionHeader header = parser.parseMotionHeader(motionLine);
    const Hierarchy& hierarchy = parser.hierarchy();

    Skeleton skeleton;
    intern::FramePlan plan;
    buildSkeleton(hierarchy, skeleton, plan);

    const char* dataEnd = text.data() + text.size();
    const std::string_view data(header.data, static_cast<size_t>(dataEnd - header.data));
    const intern::FrameLines lines =
        intern::scanFrameLines(data, header.dataLine, chunkCount(data.size()), header.frames);
    if (lines.count > INT_MAX)
        parser.fail(header.framesLine, "more than " + std::to_string(INT_MAX) + " frame lines");
    // A partial last line is where the file was cut, not a frame.
    const int partialValues =
        lines.count > 0 ? intern::partialValueCount(lines.lastBegin, dataEnd, plan.valuesPerLine) : -1;
    const int frames = static_cast<int>(lines.count) - (partialValues >= 0 ? 1 : 0);
    const int lastLine = static_cast<int>(std::min<int64_t>(lines.lineAfterLast - 1, INT_MAX));
    const int endLine = partialValues >= 0 ? lastLine : static_cast<int>(std::min<int64_t>(lines.lineAfterLast, INT_MAX));

    // Storage follows the lines present (never Frames:), and the lines
    // present are bounded by the file's size; this bounds it tighter still.
    const size_t bytesPerFrame =
        sizeof(Eigen::Quaterniond) * skeleton.jointCount() + sizeof(Eigen::Vector3d) * skeleton.translatedJointCount();
    if (static_cast<double>(bytesPerFrame) * frames > kStorageAllowance + kStoragePerInputByte * double(text.size()))
        parser.fail(header.framesLine, std::to_string(frames) + " frames of " + std::to_string(skeleton.jointCount()) +
                                           " joints need more memory than a file of this size can justify");

    // Options::maxThreads bounds the threads that fill the motion, not how
    // the work is cut.
    std::optional<runtime::ThreadLimit> threadLimit;
    if (options.maxThreads > 0)
        threadLimit.emplace(options.maxThreads);
    Motion motion =
        intern::allocateMotion(std::move(skeleton), frames, header.frameTime, static_cast<int>(lines.splits.size()));
    const std::string declared =
        "Frames: on line " + std::to_string(header.framesLine) + " says " + std::to_string(header.frames);
    try {
        parseAllFrames(plan, lines, frames, dataEnd, motion, name, options);
    } catch (const FormatError& e) {
        // A bad line past the declared frames is more likely text after the
        // frames than a frame the header forgot: say so.
        if (e.kind() != FormatError::Kind::BadInput || lines.count <= header.frames || e.line() < lines.lineOfFrameAfter)
            throw;
        throw FormatError(e.kind(), e.file(), e.line(),
                          e.reason() + " (" + declared + "; is this text after the frames?)");
    }

    auto warn = [&](int line, const std::string& what) {
        if (options.warnings)
            options.warnings->push_back(FormatWarning{name, line, what});
    };
    const std::string partialNote =
        partialValues >= 0 ? "line " + std::to_string(lastLine) + " holds a partial frame (" +
                                 std::to_string(partialValues) + " of " + std::to_string(plan.valuesPerLine) +
                                 " values)"
                           : std::string();
    if (frames < header.frames) {
        const std::string ends = "the file ends after " + std::to_string(frames) + " of the " +
                                 std::to_string(header.frames) + " frames that Frames: on line " +
                                 std::to_string(header.framesLine) + " declares" +
                                 (partialNote.empty() ? std::string() : "; " + partialNote);
        if (!options.allowTruncated)
            throw FormatError(FormatError::Kind::BadInput, name, endLine, ends,
                              Truncation{frames, header.frames});
        warn(endLine, ends + "; the " + std::to_string(frames) + " complete frame" + (frames == 1 ? " was" : "s were") +
                          " read");
    } else {
        if (frames > header.frames)
            warn(header.framesLine, declared + ", but the file holds " + std::to_string(frames) +
                                        " complete frame lines; all " + std::to_string(frames) + " were read");
        if (!partialNote.empty())
            warn(lastLine, partialNote + " after the complete frames; it was not read");
    }
    if (options.progress)
        options.progress(1.0);
    motion.skeleton().assignRoles();
    return motion;
}

}  // namespace kinema
