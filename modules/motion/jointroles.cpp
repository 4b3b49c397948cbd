// Joint roles and body part masks.
//
// Roles come from two independent passes that agree on every shipped rig:
//
// - by name: hands, elbows, feet, knees, toes, head and neck are recognised
//   from the words of the joint names (intern/jointnames.cpp);
// - by structure: the rest pose's topology and bone lengths (below).
//
// Names are trusted where they match; structure fills the rest. Roles whose
// names are ambiguous between rigs are never taken from names: "LeftShoulder"
// is the clavicle in CMU files and the ball joint in 3ds Max files, and "Hip"
// is the pelvis in iClone and the thigh in 3ds Max. The shoulder is always the
// joint where the bone that ends at the elbow starts, the hip the one where
// the bone ending at the knee starts, the spine the joint the two arms branch
// from and the pelvis the joint where legs and spine part.
//
// Assumptions of the structure pass (a humanoid, documented here because a
// rig that breaks them gets no roles from structure, only from names):
// - the five longest chains of the tree are the two legs, the two arms and
//   the head (chain = a path that continues along the longest child);
// - the root sits at or below the pelvis, so the three chains that part
//   highest in the tree (deepest common ancestor) are the arms and the head;
// - of those three, the two arms are the most alike (mirrored rigs);
// - left is up x forward with up from pelvis to spine and forward from the
//   feet to the toes in the rest pose. Where the rest pose says nothing
//   (the iClone rig's offsets are in bone-local axes, so its rest toes point
//   along the leg), the BVH convention applies: facing +Z when Y is up,
//   facing -Y when Z is up.
// Only topology and bone lengths are used for everything else, never the
// direction of a bone, so rigs whose zero-rotation pose is not a T-pose work.

#include "jointroles.h"

#include "skeleton.h"

#include "intern/jointnames.h"
#include "intern/skeletontopology.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <initializer_list>

namespace kinema {

namespace {

using RoleSet = std::array<int, kJointRoleCount>;
using intern::JointNameInfo;
using intern::Topology;

constexpr std::array<std::string_view, kJointRoleCount> kRoleNames = {
    "pelvis",     "spine",       "neck",      "head",       "left-shoulder", "right-shoulder",
    "left-elbow", "right-elbow", "left-hand", "right-hand", "left-hip",      "right-hip",
    "left-knee",  "right-knee",  "left-foot", "right-foot", "left-toe",      "right-toe"};

constexpr std::array<std::string_view, kBodyPartCount> kBodyPartNames = {
    "head", "torso", "left-arm", "right-arm", "left-leg", "right-leg", "upper-body", "lower-body"};

// Lowercase without separators, so "Left_Hand", "left-hand" and "leftHand" match.
std::string looseKey(std::string_view name)
{
    std::string key;
    for (char c : name)
        if (std::isalnum(static_cast<unsigned char>(c)))
            key.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    return key;
}

RoleSet noRoles()
{
    RoleSet roles;
    roles.fill(-1);
    return roles;
}

int& at(RoleSet& roles, JointRole role) { return roles[static_cast<int>(role)]; }
int at(const RoleSet& roles, JointRole role) { return roles[static_cast<int>(role)]; }

// The roles of one side: index 0 left, 1 right.
constexpr JointRole kShoulder[2] = {JointRole::LeftShoulder, JointRole::RightShoulder};
constexpr JointRole kElbow[2] = {JointRole::LeftElbow, JointRole::RightElbow};
constexpr JointRole kHand[2] = {JointRole::LeftHand, JointRole::RightHand};
constexpr JointRole kHip[2] = {JointRole::LeftHip, JointRole::RightHip};
constexpr JointRole kKnee[2] = {JointRole::LeftKnee, JointRole::RightKnee};
constexpr JointRole kFoot[2] = {JointRole::LeftFoot, JointRole::RightFoot};
constexpr JointRole kToe[2] = {JointRole::LeftToe, JointRole::RightToe};

// The end of a limb seen from its hub: the first joint that splits, or the
// last joint when nothing does.
int limbEnd(const Topology& t, const std::vector<int>& path)
{
    int last = -1;
    for (size_t i = 1; i < path.size(); ++i) {
        if (!t.isJoint(path[i]))
            break;
        last = path[i];
        if (i + 1 < path.size() && t.splits(path[i], path[i + 1]))
            return t.placeHead(path[i]);
    }
    return last >= 0 ? t.placeHead(last) : -1;
}

struct Chain {
    double length = 0.0;
    int leaf = -1;
};

// The five limbs as the five longest chains of a longest-path decomposition.
std::vector<Chain> longestChains(const Topology& t, size_t count)
{
    std::vector<Chain> chains;
    for (int node = 0; node < t.root(); ++node) {
        const int p = t.parent(node);
        if (p == t.root() || t.heavyChild(p) != node)
            chains.push_back({t.branchReach(node), t.chainLeaf(node)});
    }
    std::stable_sort(chains.begin(), chains.end(), [](const Chain& a, const Chain& b) { return a.length > b.length; });
    if (chains.size() > count)
        chains.resize(count);
    return chains;
}

// Hip, knee, foot and toe along a leg: the thigh and the shin are the two
// adjacent bones with the largest sum.
void legRoles(const Topology& t, int hub, int leaf, int& hip, int& knee, int& foot, int& toe)
{
    std::vector<int> places;  // first node of each place along the path
    for (int node : t.path(hub, leaf))
        if (places.empty() || t.cum(node) - t.cum(places.back()) >= t.eps())
            places.push_back(node);
    hip = knee = foot = toe = -1;
    if (places.size() < 4)
        return;
    size_t best = 1;
    double bestSum = -1.0;
    for (size_t i = 1; i + 2 < places.size(); ++i) {
        const double sum = t.cum(places[i + 2]) - t.cum(places[i]);
        if (sum > bestSum) {
            bestSum = sum;
            best = i;
        }
    }
    hip = t.placeHead(places[best]);
    knee = t.placeHead(places[best + 1]);
    foot = t.placeHead(places[best + 2]);
    if (best + 3 < places.size() && t.isJoint(places[best + 3]))
        toe = t.placeHead(places[best + 3]);
}

Eigen::Vector3d leftDirection(const Topology& t, int pelvis, int spine, int head, const int feet[2], const int toes[2])
{
    Eigen::Vector3d up = t.position(spine >= 0 ? spine : head) - t.position(pelvis);
    if (up.norm() < t.eps() && head >= 0)
        up = t.position(head) - t.position(pelvis);
    up = up.norm() > t.eps() ? up.normalized() : Eigen::Vector3d::UnitY();
    Eigen::Vector3d forward = Eigen::Vector3d::Zero();
    double footLength = 0.0;
    for (int s = 0; s < 2; ++s) {
        if (feet[s] < 0 || toes[s] < 0)
            continue;
        const Eigen::Vector3d d = t.position(toes[s]) - t.position(feet[s]);
        forward += d - d.dot(up) * up;
        footLength += d.norm();
    }
    if (footLength <= t.eps() || forward.norm() < 0.25 * footLength) {
        Eigen::Index axis;
        up.cwiseAbs().maxCoeff(&axis);
        forward = axis == 2 ? Eigen::Vector3d(0.0, -1.0, 0.0) : Eigen::Vector3d(0.0, 0.0, 1.0);
        forward -= forward.dot(up) * up;
    }
    return up.cross(forward.normalized());
}

// Whether the second limb of a pair is the left one: the sign along the left
// direction of the first two points that differ, `first` then `second`.
bool secondIsLeft(const Topology& t, const Eigen::Vector3d& left, const int first[2], const int second[2])
{
    for (const int* ends : {first, second}) {
        if (ends[0] < 0 || ends[1] < 0)
            continue;
        const double d = (t.position(ends[0]) - t.position(ends[1])).dot(left);
        if (std::abs(d) > t.eps())
            return d < 0;
    }
    return false;
}

RoleSet rolesByStructure(const Topology& t)
{
    RoleSet roles = noRoles();
    const std::vector<Chain> chains = longestChains(t, 5);
    if (chains.size() < 5 || chains[4].length <= t.eps())
        return roles;

    // The upper triple: the three chains whose common ancestor is deepest.
    std::array<int, 3> upper{};
    int bestDepth = -1;
    double bestRest = -1.0;
    for (int i = 0; i < 5; ++i)
        for (int j = i + 1; j < 5; ++j)
            for (int k = j + 1; k < 5; ++k) {
                const int hub = t.lca(t.lca(chains[i].leaf, chains[j].leaf), chains[k].leaf);
                double rest = 0.0;
                for (int m = 0; m < 5; ++m)
                    if (m != i && m != j && m != k)
                        rest += chains[m].length;
                if (t.depth(hub) > bestDepth || (t.depth(hub) == bestDepth && rest > bestRest)) {
                    bestDepth = t.depth(hub);
                    bestRest = rest;
                    upper = {i, j, k};
                }
            }
    int legLeaves[2];
    for (int m = 0, n = 0; m < 5; ++m)
        if (std::find(upper.begin(), upper.end(), m) == upper.end())
            legLeaves[n++] = chains[m].leaf;
    const int upperHub = t.lca(t.lca(chains[upper[0]].leaf, chains[upper[1]].leaf), chains[upper[2]].leaf);

    // The arms are the most alike pair of the three; the head is the other one.
    auto unlikeness = [&](int a, int b) {
        const double la = t.cum(a) - t.cum(upperHub), lb = t.cum(b) - t.cum(upperHub);
        const double na = t.depth(a) - t.depth(upperHub), nb = t.depth(b) - t.depth(upperHub);
        return std::abs(la - lb) / std::max({la, lb, t.eps()}) + std::abs(na - nb) / std::max({na, nb, 1.0});
    };
    int headChain = 2;
    double bestLikeness = 1e300;
    for (int drop = 0; drop < 3; ++drop) {
        const int a = chains[upper[(drop + 1) % 3]].leaf, b = chains[upper[(drop + 2) % 3]].leaf;
        if (const double u = unlikeness(a, b); u < bestLikeness) {
            bestLikeness = u;
            headChain = drop;
        }
    }
    const int headLeaf = chains[upper[headChain]].leaf;
    int armLeaves[2] = {chains[upper[(headChain + 1) % 3]].leaf, chains[upper[(headChain + 2) % 3]].leaf};

    const int spine = t.lca(armLeaves[0], armLeaves[1]);
    const int neck = t.childToward(upperHub, headLeaf);
    const int head = neck >= 0 ? limbEnd(t, t.path(neck, headLeaf)) : -1;
    at(roles, JointRole::Spine) = t.isJoint(spine) ? spine : -1;
    at(roles, JointRole::Neck) = t.isJoint(neck) ? neck : -1;
    at(roles, JointRole::Head) = head >= 0 ? head : (t.isJoint(neck) ? neck : -1);

    int hands[2], elbows[2], shoulders[2];
    for (int s = 0; s < 2; ++s) {
        hands[s] = limbEnd(t, t.path(spine, armLeaves[s]));
        elbows[s] = hands[s] >= 0 ? t.previousPlace(hands[s]) : -1;
        shoulders[s] = elbows[s] >= 0 ? t.previousPlace(elbows[s]) : -1;
    }
    const int legHub = t.lca(legLeaves[0], legLeaves[1]);
    int hips[2], knees[2], feet[2], toes[2];
    for (int s = 0; s < 2; ++s)
        legRoles(t, legHub, legLeaves[s], hips[s], knees[s], feet[s], toes[s]);
    const int pelvis = t.lca(legHub, spine);
    if (!t.isJoint(pelvis))
        return roles;
    at(roles, JointRole::Pelvis) = pelvis;

    const Eigen::Vector3d left = leftDirection(t, pelvis, spine, head, feet, toes);
    if (secondIsLeft(t, left, shoulders, hands)) {
        std::swap(hands[0], hands[1]);
        std::swap(elbows[0], elbows[1]);
        std::swap(shoulders[0], shoulders[1]);
    }
    if (secondIsLeft(t, left, hips, feet)) {
        std::swap(hips[0], hips[1]);
        std::swap(knees[0], knees[1]);
        std::swap(feet[0], feet[1]);
        std::swap(toes[0], toes[1]);
    }
    for (int s = 0; s < 2; ++s) {
        at(roles, kHand[s]) = hands[s];
        at(roles, kElbow[s]) = elbows[s];
        at(roles, kShoulder[s]) = shoulders[s];
        at(roles, kHip[s]) = hips[s];
        at(roles, kKnee[s]) = knees[s];
        at(roles, kFoot[s]) = feet[s];
        at(roles, kToe[s]) = toes[s];
    }
    return roles;
}

// The shallowest joint whose name says `test` (on `side`), optionally below `under`.
template <typename Test>
int shallowestNamed(const Topology& t, const std::vector<JointNameInfo>& names, int side, Test test, int under = -1)
{
    int best = -1;
    for (int j = 0; j < t.jointCount(); ++j) {
        if (!test(names[j]) || (side != 2 && names[j].side != side))
            continue;
        if (under >= 0 && (!t.isAncestor(under, j) || under == j))
            continue;
        // Among equals (MakeHuman's five toes) the one on the longest chain.
        if (best < 0 || t.depth(j) < t.depth(best)
            || (t.depth(j) == t.depth(best) && t.branchReach(j) > t.branchReach(best)))
            best = j;
    }
    return best;
}

// The nearest ancestor of `node` whose name says `test`.
template <typename Test>
int nearestNamedAncestor(const Topology& t, const std::vector<JointNameInfo>& names, int node, Test test)
{
    for (int x = t.parent(node); t.isJoint(x); x = t.parent(x))
        if (test(names[x]))
            return x;
    return -1;
}

RoleSet rolesByName(const Topology& t, const std::vector<JointNameInfo>& names)
{
    RoleSet roles = noRoles();
    for (int s = 0; s < 2; ++s) {
        const int side = s == 0 ? 1 : -1;
        const int hand = shallowestNamed(t, names, side, [](const JointNameInfo& n) { return n.isHand(); });
        at(roles, kHand[s]) = hand;
        if (hand >= 0)
            at(roles, kElbow[s]) = nearestNamedAncestor(t, names, hand, [](const JointNameInfo& n) { return n.isElbow(); });
        const int foot = shallowestNamed(t, names, side, [](const JointNameInfo& n) { return n.isFoot(); });
        at(roles, kFoot[s]) = foot;
        if (foot >= 0) {
            at(roles, kKnee[s]) = nearestNamedAncestor(t, names, foot, [](const JointNameInfo& n) { return n.isKnee(); });
            // Toes often carry no side of their own ("toe1" under "LeftFoot").
            const auto toe = [side](const JointNameInfo& n) { return n.isToe() && (n.side == side || n.side == 0); };
            at(roles, kToe[s]) = shallowestNamed(t, names, 2, toe, foot);
        }
    }
    const int head = shallowestNamed(t, names, 0, [](const JointNameInfo& n) { return n.isHead(); });
    at(roles, JointRole::Head) = head;
    const auto neck = [](const JointNameInfo& n) { return n.isNeck(); };
    int neckJoint = -1;
    if (head >= 0) {
        for (int x = t.parent(head); t.isJoint(x); x = t.parent(x))
            if (neck(names[x]))
                neckJoint = x;  // the last one found is the shallowest
    } else {
        neckJoint = shallowestNamed(t, names, 0, neck);
    }
    at(roles, JointRole::Neck) = neckJoint;
    return roles;
}

// Votes whether the structure pass put left and right the other way round
// from the names: a name-found joint of a side belongs to the limb whose end
// it shares the deeper common ancestor with.
bool sidesDisagree(const Topology& t, const RoleSet& byStructure, const RoleSet& byName, const JointRole ends[2],
                   std::initializer_list<const JointRole*> family)
{
    const int leftEnd = at(byStructure, ends[0]), rightEnd = at(byStructure, ends[1]);
    if (leftEnd < 0 || rightEnd < 0)
        return false;
    int votes = 0;
    for (const JointRole* pair : family)
        for (int s = 0; s < 2; ++s) {
            const int j = at(byName, pair[s]);
            if (j < 0)
                continue;
            const int dl = t.depth(t.lca(j, leftEnd)), dr = t.depth(t.lca(j, rightEnd));
            if (dl != dr)
                votes += ((dl > dr) == (s == 0)) ? 1 : -1;
        }
    return votes < 0;
}

void swapSides(RoleSet& roles, std::initializer_list<const JointRole*> family)
{
    for (const JointRole* pair : family)
        std::swap(at(roles, pair[0]), at(roles, pair[1]));
}

}  // namespace

std::string_view jointRoleName(JointRole role)
{
    const auto i = static_cast<size_t>(role);
    return i < kRoleNames.size() ? kRoleNames[i] : std::string_view();
}

std::optional<JointRole> jointRoleFromName(std::string_view name)
{
    const std::string key = looseKey(name);
    for (size_t i = 0; i < kRoleNames.size(); ++i)
        if (looseKey(kRoleNames[i]) == key)
            return static_cast<JointRole>(i);
    return std::nullopt;
}

std::string_view bodyPartName(BodyPart part)
{
    const auto i = static_cast<size_t>(part);
    return i < kBodyPartNames.size() ? kBodyPartNames[i] : std::string_view();
}

std::optional<BodyPart> bodyPartFromName(std::string_view name)
{
    const std::string key = looseKey(name);
    for (size_t i = 0; i < kBodyPartNames.size(); ++i)
        if (looseKey(kBodyPartNames[i]) == key)
            return static_cast<BodyPart>(i);
    return std::nullopt;
}

void Skeleton::assignRoles()
{
    m_roles = noRoles();
    if (m_joints.empty())
        return;
    std::vector<JointNameInfo> names;
    names.reserve(m_joints.size());
    for (const Joint& j : m_joints)
        names.push_back(intern::parseJointName(j.name));
    const Topology t(*this, names);

    RoleSet structure = rolesByStructure(t);
    const RoleSet named = rolesByName(t, names);
    if (sidesDisagree(t, structure, named, kHand, {kHand, kElbow}))
        swapSides(structure, {kHand, kElbow, kShoulder});
    if (sidesDisagree(t, structure, named, kFoot, {kFoot, kKnee, kToe}))
        swapSides(structure, {kFoot, kKnee, kHip, kToe});

    RoleSet roles = structure;
    for (JointRole r : {JointRole::Head, JointRole::Neck, kHand[0], kHand[1], kFoot[0], kFoot[1]})
        if (at(named, r) >= 0)
            at(roles, r) = at(named, r);

    // Limb joints above the hand and the foot follow from them, so names and
    // structure cannot mix joints of different chains.
    for (int s = 0; s < 2; ++s) {
        const int hand = at(roles, kHand[s]);
        int elbow = -1;
        if (hand >= 0) {
            elbow = at(named, kElbow[s]);
            if (!t.isAncestor(elbow, hand) || elbow == hand)
                elbow = t.previousPlace(hand);
        }
        at(roles, kElbow[s]) = elbow;
        at(roles, kShoulder[s]) = elbow >= 0 ? t.previousPlace(elbow) : -1;

        const int foot = at(roles, kFoot[s]);
        int knee = -1, toe = -1;
        if (foot >= 0) {
            knee = at(named, kKnee[s]);
            if (!t.isAncestor(knee, foot) || knee == foot)
                knee = t.previousPlace(foot);
            for (int candidate : {at(named, kToe[s]), at(structure, kToe[s])})
                if (toe < 0 && candidate >= 0 && candidate != foot && t.isAncestor(foot, candidate))
                    toe = candidate;
        }
        at(roles, kKnee[s]) = knee;
        at(roles, kHip[s]) = knee >= 0 ? t.previousPlace(knee) : -1;
        at(roles, kToe[s]) = toe;
    }

    const int head = at(roles, JointRole::Head);
    if (at(roles, JointRole::Neck) >= 0 && head >= 0 && !t.isAncestor(at(roles, JointRole::Neck), head))
        at(roles, JointRole::Neck) = -1;

    const int shoulders = t.lca(at(roles, kShoulder[0]), at(roles, kShoulder[1]));
    if (t.isJoint(shoulders) && shoulders != at(roles, kShoulder[0]) && shoulders != at(roles, kShoulder[1]))
        at(roles, JointRole::Spine) = shoulders;
    const int spine = at(roles, JointRole::Spine);
    const int hips = t.lca(at(roles, kHip[0]), at(roles, kHip[1]));
    const int upper = spine >= 0 ? spine : head;
    if (hips >= 0 && upper >= 0 && t.isJoint(t.lca(hips, upper)))
        at(roles, JointRole::Pelvis) = t.lca(hips, upper);

    for (int& joint : roles)
        if (!t.isJoint(joint))
            joint = -1;
    m_roles = roles;
}

std::vector<std::string> Skeleton::overrideRoles(const std::map<JointRole, std::string>& roleToJoint)
{
    std::vector<std::string> missing;
    for (const auto& [role, name] : roleToJoint) {
        int joint = findJoint(name);
        if (joint < 0) {
            // Exporters disagree on case ("hips" vs "Hips"); accept either when unambiguous.
            int matches = 0;
            for (int i = 0; i < jointCount(); ++i) {
                const std::string& n = m_joints[i].name;
                if (n.size() == name.size()
                    && std::equal(n.begin(), n.end(), name.begin(), [](char a, char b) {
                           return std::tolower(static_cast<unsigned char>(a))
                                  == std::tolower(static_cast<unsigned char>(b));
                       })) {
                    joint = i;
                    ++matches;
                }
            }
            if (matches != 1)
                joint = -1;
        }
        if (joint < 0 || static_cast<int>(role) >= kJointRoleCount) {
            missing.push_back(name);
            continue;
        }
        setRoleJoint(role, joint);
    }
    return missing;
}

JointMask Skeleton::bodyPartMask(BodyPart part) const
{
    const int n = jointCount();
    JointMask mask(n);
    auto isAncestor = [&](int a, int j) {
        for (; j >= 0; j = m_joints[j].parent)
            if (j == a)
                return true;
        return false;
    };
    auto subtree = [&](int top) {
        JointMask sub(n);
        if (top < 0)
            return sub;
        for (int j = top; j < n; ++j)
            if (j == top || (m_joints[j].parent >= 0 && sub.contains(m_joints[j].parent)))
                sub.set(j);
        return sub;
    };
    auto lca = [&](int a, int b) {
        for (int x = a; x >= 0; x = m_joints[x].parent)
            if (isAncestor(x, b))
                return x;
        return -1;
    };
    // The limb root: the child of the hub the limb branches from (the common
    // ancestor of both sides, which catches the clavicle and CMU's zero-length
    // hip joints), on the way to `joint`.
    auto limbRoot = [&](int joint, int other, int fallbackHub) {
        const int hub = other >= 0 ? lca(joint, other) : fallbackHub;
        if (hub < 0 || hub == joint || !isAncestor(hub, joint))
            return joint;
        int x = joint;
        while (m_joints[x].parent != hub)
            x = m_joints[x].parent;
        return x;
    };
    auto firstOf = [&](std::initializer_list<JointRole> roles) {
        for (JointRole r : roles)
            if (roleJoint(r) >= 0)
                return roleJoint(r);
        return -1;
    };
    auto arm = [&](int s) {
        const int j = firstOf({kShoulder[s], kElbow[s], kHand[s]});
        return j < 0 ? JointMask(n) : subtree(limbRoot(j, firstOf({kShoulder[1 - s], kElbow[1 - s], kHand[1 - s]}),
                                                       roleJoint(JointRole::Spine)));
    };
    auto leg = [&](int s) {
        const int j = firstOf({kHip[s], kKnee[s], kFoot[s]});
        return j < 0 ? JointMask(n) : subtree(limbRoot(j, firstOf({kHip[1 - s], kKnee[1 - s], kFoot[1 - s]}),
                                                       roleJoint(JointRole::Pelvis)));
    };
    auto headMask = [&] { return subtree(firstOf({JointRole::Neck, JointRole::Head})); };
    const int pelvis = roleJoint(JointRole::Pelvis);
    auto torso = [&] {
        JointMask t = subtree(pelvis);
        JointMask limbs = headMask();
        limbs |= arm(0);
        limbs |= arm(1);
        limbs |= leg(0);
        limbs |= leg(1);
        for (int j : limbs.indices())
            t.set(j, false);
        return t;
    };
    auto upperBody = [&] {
        const int top = firstOf({JointRole::Spine, JointRole::Neck, JointRole::Head});
        if (pelvis < 0 || top < 0)
            return JointMask(n);
        if (top != pelvis && isAncestor(pelvis, top))
            return subtree(limbRoot(top, -1, pelvis));
        // No spine joint between pelvis and chest: head, arms and what else
        // hangs off the pelvis besides the legs.
        JointMask u = torso();
        u.set(pelvis, false);
        u |= headMask();
        u |= arm(0);
        u |= arm(1);
        return u;
    };

    switch (part) {
    case BodyPart::Head: return headMask();
    case BodyPart::Torso: return torso();
    case BodyPart::LeftArm: return arm(0);
    case BodyPart::RightArm: return arm(1);
    case BodyPart::LeftLeg: return leg(0);
    case BodyPart::RightLeg: return leg(1);
    case BodyPart::UpperBody: return upperBody();
    case BodyPart::LowerBody: {
        // Everything that is not upper body, so every joint has a half: the
        // root above the pelvis (iClone's RL_BoneRoot) belongs to the legs' side.
        const JointMask u = upperBody();
        if (u.empty())
            return mask;
        for (int j = 0; j < n; ++j)
            mask.set(j, !u.contains(j));
        return mask;
    }
    }
    return mask;
}

}  // namespace kinema
