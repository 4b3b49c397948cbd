#pragma once

// A seeded generator of our own, for k-means starts, layouts and swarms.
// std:: distributions differ between standard libraries, so the same seed
// would give other clusters, layouts and suggestions on another machine;
// these integer-only recipes give the same stream everywhere.

#include <cstdint>

namespace kinema {

// splitmix64 (Steele, Lea, Flood, "Fast splittable pseudorandom number
// generators", 2014): spreads one 64-bit seed over the xoshiro state, so
// seeds 1, 2, 3 give unrelated streams and no state is zero.
inline uint64_t splitMix64(uint64_t& state)
{
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// xoshiro256** (Blackman, Vigna, "Scrambled linear pseudorandom number
// generators", 2018).
class Random {
public:
    explicit Random(uint64_t seed)
    {
        uint64_t s = seed;
        for (uint64_t& word : m_state)
            word = splitMix64(s);
    }

    uint64_t next()
    {
        const uint64_t result = rotl(m_state[1] * 5, 7) * 9;
        const uint64_t t = m_state[1] << 17;
        m_state[2] ^= m_state[0];
        m_state[3] ^= m_state[1];
        m_state[1] ^= m_state[2];
        m_state[0] ^= m_state[3];
        m_state[2] ^= t;
        m_state[3] = rotl(m_state[3], 45);
        return result;
    }

    // Uniform in [0, 1): the top 53 bits, exact in a double.
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

    // Uniform integer in [0, n) for n > 0 (the multiply-shift of Lemire's
    // "Fast random integer generation in an interval"; the bias is below
    // n / 2^64, far under anything these algorithms can notice).
    uint64_t below(uint64_t n) { return static_cast<uint64_t>((static_cast<unsigned __int128>(next()) * n) >> 64); }

private:
    static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    uint64_t m_state[4];
};

}  // namespace kinema
