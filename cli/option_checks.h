#pragma once
// Bounds on numeric options, checked where the value enters: `--steps abc` says it is not a
// number, `--fps 1e12` says which limit it passes.

#include <CLI/CLI.hpp>

#include "core/bounded_number.h"
#include "core/text_scanner.h"
#include "mocap/skeleton.h"

namespace tdbn::cli {

// Model steps one `tdbn generate` or one stability run of `tdbn experiment` may produce (41 minutes
// at 40 Hz, about 400 MB of output).
inline constexpr int kMaxSteps = 100000;

// A CLI11 check: the option's text is a number in [lo, hi] (a whole number when `whole`).
inline CLI::Validator bounded(double lo, double hi, bool whole = false) {
    return CLI::Validator([=](std::string& text) { return bounded_number_problem(text, lo, hi, whole); },
                          short_number(lo) + ".." + short_number(hi));
}

}  // namespace tdbn::cli
