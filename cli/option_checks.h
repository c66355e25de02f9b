#pragma once
// Bounds on numeric options, checked where the value enters: `--steps abc` says it is not a
// number, `--fps 1e12` says which limit it passes.

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "core/bounded_number.h"
#include "core/text_scanner.h"
#include "mocap/skeleton.h"

namespace tdbn::cli {

// Model steps one `tdbn generate` or one stability run of `tdbn experiment` may produce (41 minutes
// at 40 Hz, about 400 MB of output).
inline constexpr int kMaxSteps = 100000;

// A CLI11 check: the option's text is a number in [lo, hi] (a whole number when `whole`).
inline CLI::Validator bounded(double lo, double hi, bool whole = false) {
    return CLI::Validator(
        [=](std::string& text) { return bounded_number_problem(text, lo, hi, whole); },
        short_number(lo) + ".." + short_number(hi));
}

// A CLI11 check for a seed: a whole number in 0..2^64-1, exactly (a double bound cannot tell
// 2^64 from 2^64-1).
inline CLI::Validator seed_number() {
    return CLI::Validator(
        [](std::string& text) {
            if (std::string problem =
                    bounded_number_problem(text, 0, std::numeric_limits<double>::max(), true);
                !problem.empty())
                return problem;
            const std::string_view t = trim(text);
            const std::size_t from = !t.empty() && t.front() == '+' ? 1 : 0;
            std::uint64_t value = 0;
            const auto [end, ec] = std::from_chars(t.data() + from, t.data() + t.size(), value);
            if (ec == std::errc::result_out_of_range)
                return quote_token(t) + " is more than the limit of 2^64-1";
            if (ec != std::errc() || end != t.data() + t.size())
                return quote_token(t) + " is not a whole number";
            return std::string();
        },
        "0..2^64-1");
}

}  // namespace tdbn::cli
