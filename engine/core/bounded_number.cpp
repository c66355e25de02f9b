#include "core/bounded_number.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

#include "core/text_scanner.h"

namespace tdbn {

std::string bounded_number_problem(std::string_view text, double lo, double hi, bool whole) {
    const std::string_view t = trim(text);
    const char* first = t.data();
    const char* last = t.data() + t.size();
    if (first != last && *first == '+') ++first;
    double value = 0;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    const bool number =
        !t.empty() && ptr == last && (ec == std::errc() || ec == std::errc::result_out_of_range);
    const bool digits_only =
        std::all_of(first, last, [](char c) { return c >= '0' && c <= '9'; }) ||
        (first != last && *first == '-' &&
         std::all_of(first + 1, last, [](char c) { return c >= '0' && c <= '9'; }));
    if (!number || (whole && !digits_only))
        return quote_token(t) + (whole ? " is not a whole number" : " is not a number");
    if (ec == std::errc::result_out_of_range)
        return quote_token(t) + " is out of range (limits " + short_number(lo) + " .. " +
               short_number(hi) + ")";
    if (!std::isfinite(value)) return quote_token(t) + " is not a finite number";
    const auto shown = [whole](double v) {
        return whole && std::abs(v) < 1e15 ? std::to_string(static_cast<long long>(v))
                                           : short_number(v);
    };
    if (value < lo) return shown(value) + " is less than the minimum of " + shown(lo);
    if (value > hi) return shown(value) + " is more than the limit of " + shown(hi);
    return "";
}

}  // namespace tdbn
