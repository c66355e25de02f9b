#include "core/random.h"

#include <algorithm>
#include <cmath>

namespace tdbn {
namespace {
std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}
}  // namespace

Rng::Rng(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t x = seed ^ (stream * 0xd1b54a32d192ed03ull + 0x8bb84b93962eacc9ull);
    for (auto& s : s_) s = splitmix64(x);
}

DrawBound::DrawBound(std::uint64_t bound)
    : n(std::max<std::uint64_t>(bound, 1)),  // 0 (an empty range) would divide by zero: draw 0
      limit(~std::uint64_t(0) - (~std::uint64_t(0) % n)),
      reciprocal(~std::uint64_t(0) / n) {}

std::uint64_t Rng::below(std::uint64_t n) {
    const std::uint64_t limit = ~std::uint64_t(0) - (~std::uint64_t(0) % n);
    std::uint64_t r;
    do r = next_u64();
    while (r >= limit);
    return r % n;
}

namespace {
// A point drawn uniformly in the unit disc without its centre, as the polar method draws it.
struct PolarPoint {
    double u, v, s;
};
}  // namespace

double Rng::normal() {
    if (has_spare_) {
        has_spare_ = false;
        return spare_;
    }
    double u, v, s;
    do {
        u = 2.0 * uniform() - 1.0;
        v = 2.0 * uniform() - 1.0;
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
}

void Rng::normals(double* out, std::size_t n) {
    std::size_t i = 0;
    if (n > 0 && has_spare_) {
        out[i++] = spare_;
        has_spare_ = false;
    }
    constexpr std::size_t kBlock = 32;
    PolarPoint p[kBlock];
    double f[kBlock];
    while (i < n) {
        const std::size_t pairs = std::min(kBlock, (n - i + 1) / 2);
        // As many candidates as points still wanted, each kept if inside the disc: no branch per
        // candidate, and the block is full exactly at an accepted candidate, so the draws are
        // those of the loop in normal().
        for (std::size_t got = 0; got < pairs;) {
            for (std::size_t k = pairs - got; k > 0; --k) {
                PolarPoint& q = p[got];
                q.u = 2.0 * uniform() - 1.0;
                q.v = 2.0 * uniform() - 1.0;
                q.s = q.u * q.u + q.v * q.v;
                got += static_cast<std::size_t>((q.s < 1.0) & (q.s != 0.0));
            }
        }
        for (std::size_t k = 0; k < pairs; ++k) f[k] = std::log(p[k].s);
        for (std::size_t k = 0; k < pairs; ++k) f[k] = std::sqrt(-2.0 * f[k] / p[k].s);
        for (std::size_t k = 0; k < pairs; ++k) {
            out[i++] = p[k].u * f[k];
            if (i < n) {
                out[i++] = p[k].v * f[k];
            } else {
                spare_ = p[k].v * f[k];
                has_spare_ = true;
            }
        }
    }
}

}  // namespace tdbn
