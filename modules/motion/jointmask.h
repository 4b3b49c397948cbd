#pragma once

#include <algorithm>
#include <vector>

namespace kinema {

// A set of joints, by index. Edits, body parts and pose-tree nodes use it to say
// which joints they touch.
class JointMask {
public:
    JointMask() = default;
    explicit JointMask(int jointCount, bool all = false) : m_bits(jointCount, all) {}
    static JointMask all(int jointCount) { return JointMask(jointCount, true); }

    int size() const { return static_cast<int>(m_bits.size()); }
    bool contains(int joint) const { return joint >= 0 && joint < size() && m_bits[joint]; }
    void set(int joint, bool on = true) { m_bits[joint] = on; }
    int count() const { return static_cast<int>(std::count(m_bits.begin(), m_bits.end(), true)); }
    bool empty() const { return count() == 0; }
    std::vector<int> indices() const
    {
        std::vector<int> out;
        for (int i = 0; i < size(); ++i)
            if (m_bits[i])
                out.push_back(i);
        return out;
    }
    JointMask& operator|=(const JointMask& other)
    {
        for (int i = 0; i < std::min(size(), other.size()); ++i)
            if (other.m_bits[i])
                m_bits[i] = true;
        return *this;
    }
    bool operator==(const JointMask&) const = default;

private:
    std::vector<bool> m_bits;
};

}  // namespace kinema
