#include "jointnames.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace kinema::intern {

namespace {

bool isUpper(char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; }
bool isLower(char c) { return std::islower(static_cast<unsigned char>(c)) != 0; }
bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool isAlnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

// Words a one-letter side prefix may be glued to, as in the 3ds Max and
// MakeHuman rigs ("lhand", "rcollar", "lshoulder"). Only these, so that
// "lowerback" or "rib" never read as a side.
constexpr std::array<std::string_view, 28> kBodyWords = {
    "hand",  "wrist",   "elbow", "forearm", "arm",    "upperarm", "shoulder", "collar", "clavicle", "hip",
    "knee",  "foot",    "ankle", "toe",     "toes",   "thigh",    "shin",     "calf",   "leg",      "upleg",
    "thumb", "fingers", "finger", "buttock", "hipjoint", "eye",   "ear",      "index"};

constexpr std::array<std::string_view, 4> kLeftWords = {"left", "l", "lt", "lft"};
constexpr std::array<std::string_view, 4> kRightWords = {"right", "r", "rt", "rgt"};

// Helper joints that ride along a limb without being the limb's joint.
constexpr std::array<std::string_view, 11> kHelperWords = {
    "twist", "share", "sharebone", "roll", "nub", "helper", "end", "ik", "pole", "target", "corrective"};

constexpr std::array<std::string_view, 13> kFingerWords = {
    "finger", "fingers", "index", "middle", "mid", "ring", "pinky", "pinkie", "little", "thumb", "metacarpal",
    "carpal", "digit"};

template <size_t N>
bool contains(const std::array<std::string_view, N>& list, std::string_view word)
{
    return std::find(list.begin(), list.end(), word) != list.end();
}

// Splits at separators, at lower-to-upper case changes ("LeftUpLeg"), before
// the last capital of a capital run followed by a lowercase letter
// ("LHipJoint" -> L Hip Joint) and between letters and digits ("Spine1").
std::vector<std::string> tokenize(std::string_view name)
{
    std::vector<std::string> tokens;
    std::string current;
    auto flush = [&] {
        if (!current.empty())
            tokens.push_back(std::move(current));
        current.clear();
    };
    for (size_t i = 0; i < name.size(); ++i) {
        const char c = name[i];
        if (!isAlnum(c)) {
            flush();
            continue;
        }
        if (!current.empty()) {
            const char prev = name[i - 1];
            const bool next = i + 1 < name.size() && isLower(name[i + 1]);
            if ((isUpper(c) && (isLower(prev) || isDigit(prev))) || (isUpper(c) && isUpper(prev) && next)
                || (isDigit(c) != isDigit(prev)))
                flush();
        }
        current.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    }
    flush();
    return tokens;
}

}  // namespace

bool JointNameInfo::has(std::string_view word) const
{
    return std::find(words.begin(), words.end(), word) != words.end();
}

bool JointNameInfo::hasPart(std::string_view part) const
{
    return std::any_of(words.begin(), words.end(),
                       [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

bool JointNameInfo::isFinger() const
{
    return std::any_of(words.begin(), words.end(), [](const std::string& w) { return contains(kFingerWords, w); });
}

bool JointNameInfo::isHand() const
{
    return (has("hand") || has("wrist")) && !isFinger() && !helper;
}

bool JointNameInfo::isElbow() const
{
    const bool lowerArm = has("arm") && (has("fore") || has("lower") || has("lo"));
    return (has("forearm") || has("elbow") || has("lowerarm") || has("loarm") || lowerArm) && !isFinger() && !helper;
}

bool JointNameInfo::isKnee() const
{
    // CMU and Mixamo call the shin "Leg" and the thigh "UpLeg".
    const bool shinLeg = has("leg") && !has("up") && !has("upper") && !has("thigh") && !has("hip");
    return (has("knee") || has("calf") || has("shin") || has("lowerleg") || has("loleg") || shinLeg) && !helper;
}

bool JointNameInfo::isFoot() const
{
    return (has("foot") || has("ankle")) && !hasPart("toe") && !helper;
}

bool JointNameInfo::isToe() const
{
    return (hasPart("toe") || has("ball")) && !helper;
}

bool JointNameInfo::isHead() const
{
    return has("head") && side == 0 && !helper && !has("top");
}

bool JointNameInfo::isNeck() const
{
    // Not filtered by `helper`: the iClone rig's neck is "CC_Base_NeckTwist01".
    return hasPart("neck") && side == 0;
}

JointNameInfo parseJointName(std::string_view name)
{
    JointNameInfo info;
    // Namespaces such as "mixamorig:" or a Maya path prefix carry no meaning.
    if (const size_t cut = name.find_last_of(":|"); cut != std::string_view::npos)
        name.remove_prefix(cut + 1);
    info.helper = name.starts_with("__");
    for (std::string& token : tokenize(name)) {
        if (isDigit(token.front()))
            continue;
        if (contains(kLeftWords, token)) {
            info.side = info.side == 0 ? 1 : info.side;
            continue;
        }
        if (contains(kRightWords, token)) {
            info.side = info.side == 0 ? -1 : info.side;
            continue;
        }
        if (token.size() > 3 && (token[0] == 'l' || token[0] == 'r')
            && contains(kBodyWords, std::string_view(token).substr(1))) {
            if (info.side == 0)
                info.side = token[0] == 'l' ? 1 : -1;
            token.erase(0, 1);
        }
        if (contains(kHelperWords, token))
            info.helper = true;
        info.words.push_back(std::move(token));
    }
    return info;
}

}  // namespace kinema::intern
