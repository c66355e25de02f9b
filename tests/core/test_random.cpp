// The random numbers (core/random.h): block normals as the one-at-a-time ones.
#include <doctest/doctest.h>

#include <vector>

#include "core/random.h"

using namespace tdbn;

TEST_CASE("Rng::normals gives the numbers of as many normal() calls, and the same state after") {
    for (std::size_t n : {std::size_t{1}, std::size_t{2}, std::size_t{63}, std::size_t{64},
                          std::size_t{65}, std::size_t{301}}) {
        Rng one(77, 3), block(77, 3);
        if (n % 2 == 1) {  // start with a spare held
            one.normal();
            block.normal();
        }
        std::vector<double> out(n);
        block.normals(out.data(), n);
        for (std::size_t i = 0; i < n; ++i) CHECK(out[i] == one.normal());
        for (int i = 0; i < 5; ++i) CHECK(block.normal() == one.normal());
        CHECK(block.next_u64() == one.next_u64());
    }
}

TEST_CASE("Rng::below with a DrawBound gives below(n)'s numbers, and the same state after") {
    const std::uint64_t top = ~std::uint64_t(0);
    std::vector<std::uint64_t> bounds = {1,           2,        3,
                                         7,           10,       2884,
                                         81287,       1u << 31, (1ull << 32) + 1,
                                         top / 3 + 1, top / 2,  top / 2 + 1,
                                         top / 2 + 2, top - 1,  top};
    Rng pick(9);
    for (int i = 0; i < 40; ++i) bounds.push_back(1 + pick.below(top >> (pick.next_u64() % 64)));
    for (const std::uint64_t n : bounds) {
        CAPTURE(n);
        const DrawBound bound(n);
        Rng plain(31, 2), fast(31, 2);
        for (int k = 0; k < 2000; ++k) {
            const std::uint64_t want = plain.below(n), got = fast.below(bound);
            CHECK(got < n);
            if (got != want) {
                CHECK(got == want);
                break;
            }
        }
        CHECK(fast.next_u64() == plain.next_u64());
    }
    CHECK(DrawBound(0).n == 1);  // an empty range would divide by zero
}
