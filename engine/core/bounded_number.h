#pragma once
// Numbers typed by a user (command-line options): a value must be a number and lie within the
// limits that keep it from sizing absurd memory or dividing by nothing.

#include <string>
#include <string_view>

namespace tdbn {

// Why `text` is not a number in [lo, hi] (a whole number when `whole`), e.g. "'abc' is not a
// number" or "1e+12 is more than the limit of 10000"; "" when it is one.
std::string bounded_number_problem(std::string_view text, double lo, double hi, bool whole = false);

}  // namespace tdbn
