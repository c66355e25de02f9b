// Option values against their limits (core/bounded_number.h).
#include <doctest/doctest.h>

#include "core/bounded_number.h"

using namespace tdbn;

TEST_CASE("option values: not a number, out of the limits, or fine, each with a short message") {
    CHECK(bounded_number_problem("abc", 1, 100000, true) == "'abc' is not a whole number");
    CHECK(bounded_number_problem("1e3", 1, 100000, true) == "'1e3' is not a whole number");
    CHECK(bounded_number_problem("10000000", 1, 100000, true) ==
          "10000000 is more than the limit of 100000");
    CHECK(bounded_number_problem("0", 1, 100000, true) == "0 is less than the minimum of 1");
    CHECK(bounded_number_problem("300", 1, 100000, true).empty());
    CHECK(bounded_number_problem("1e12", 0.01, 10000) == "1e+12 is more than the limit of 10000");
    CHECK(bounded_number_problem("1e308", 0.01, 10000) == "1e+308 is more than the limit of 10000");
    CHECK(bounded_number_problem("1e999", 0.01, 10000) ==
          "'1e999' is out of range (limits 0.01 .. 10000)");
    CHECK(bounded_number_problem("1e-310", 1e-6, 1000) ==
          "1e-310 is less than the minimum of 1e-06");
    CHECK(bounded_number_problem("nan", 1e-6, 1000) == "'nan' is not a finite number");
    CHECK(bounded_number_problem("0.01", 1e-6, 1000).empty());
    CHECK(bounded_number_problem("", 1e-6, 1000) == "'' is not a number");
}
