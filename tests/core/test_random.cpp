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
