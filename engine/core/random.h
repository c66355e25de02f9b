#pragma once
// Seeded pseudo-random numbers that are identical on every platform and standard library:
// xoshiro256** seeded through splitmix64; normals by the Marsaglia polar method.

#include <cstddef>
#include <cstdint>

namespace tdbn {

__extension__ typedef unsigned __int128 UInt128;  // GCC and Clang: the high half of 64 x 64 bits

// A bound n for Rng::below with what its draws need worked out once: the rejection limit and a
// reciprocal that replaces the division of every draw (the same numbers as below(n)). Callers
// pass n > 0 (an empty range has nothing to draw); 0 is taken as 1 rather than divide by zero.
struct DrawBound {
    DrawBound() : DrawBound(1) {}
    explicit DrawBound(std::uint64_t n);
    std::uint64_t n, limit, reciprocal;
};

class Rng {
  public:
    // Stream `stream` of seed `seed`: different streams are independent for parallel workers.
    explicit Rng(std::uint64_t seed, std::uint64_t stream = 0);

    // 64 random bits. Inline, so that a loop of draws keeps the state in registers.
    std::uint64_t next_u64() {
        const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }
    // Uniform in [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
    // Uniform in [0, 1) with 24 random bits (for Bernoulli draws against float probabilities).
    float uniform_float() { return static_cast<float>(next_u64() >> 40) * 0x1.0p-24f; }
    // Two independent uniforms in [0, 1) with 24 random bits each, from one 64-bit draw.
    void uniform_float_pair(float& a, float& b) {
        const std::uint64_t r = next_u64();
        a = static_cast<float>(r >> 40) * 0x1.0p-24f;
        b = static_cast<float>((r >> 8) & 0xffffffu) * 0x1.0p-24f;
    }
    // Uniform integer in [0, n), n > 0, without modulo bias.
    std::uint64_t below(std::uint64_t n);
    // The same number as below(bound.n), and the same state afterwards, without a division.
    std::uint64_t below(const DrawBound& bound) {
        std::uint64_t r;
        do r = next_u64();
        while (r >= bound.limit);
        // q is floor(r / n) or at most two less (reciprocal = floor((2^64 - 1) / n)).
        const auto q =
            static_cast<std::uint64_t>((static_cast<UInt128>(r) * bound.reciprocal) >> 64);
        std::uint64_t rest = r - q * bound.n;
        while (rest >= bound.n) rest -= bound.n;
        return rest;
    }
    // Standard normal.
    double normal();
    // The next n values of normal(), into out: the same numbers, and the same state afterwards, as
    // n calls. Faster: the rejection loop draws every pair of a block first, then the logarithms
    // and roots of the block follow, independent of each other (the calls' latencies overlap).
    void normals(double* out, std::size_t n);

  private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

    std::uint64_t s_[4];
    double spare_ = 0.0;
    bool has_spare_ = false;
};

}  // namespace tdbn
