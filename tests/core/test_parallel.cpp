// The loop over independent items (core/parallel.h).
#include <doctest/doctest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "core/parallel.h"

using namespace tdbn;

TEST_CASE("parallel_for calls every index once, on any number of threads") {
    for (int threads : {1, 2, 3, 8})
        for (int count : {0, 1, 2, 7, 1000}) {
            std::vector<int> calls(static_cast<std::size_t>(count), 0);
            parallel_for(count, threads, [&](int i) { ++calls[static_cast<std::size_t>(i)]; });
            for (int c : calls) CHECK(c == 1);
        }
}

TEST_CASE("parallel_for places results by index: the same for one thread and several") {
    auto squares = [](int threads) {
        std::vector<long> out(500);
        parallel_for(500, threads, [&](int i) { out[static_cast<std::size_t>(i)] = 1L * i * i; });
        return out;
    };
    const std::vector<long> one = squares(1);
    CHECK(one[499] == 499L * 499L);
    CHECK(squares(2) == one);
    CHECK(squares(4) == one);
}

TEST_CASE("parallel_for rethrows a call's exception after the others stopped") {
    std::atomic<int> done{0};
    auto failing = [&](int i) {
        if (i == 3) throw std::runtime_error("item 3");
        ++done;
    };
    CHECK_THROWS_WITH_AS(parallel_for(100, 2, failing), "item 3", std::runtime_error);
    CHECK(done < 100);
    CHECK_THROWS_AS(parallel_for(10, 1, failing), std::runtime_error);
}
