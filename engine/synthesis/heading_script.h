#pragma once
// Heading scripts: "0@0,90@150", a target heading in degrees (about +y, relative to the start's
// facing) and the step from which it holds. Steps must increase; the first is at 0. The
// locomotion (synthesis/locomotion.h) turns towards the target at a bounded rate.

#include <string>
#include <vector>

#include "core/result.h"

namespace tdbn {

struct HeadingChange {
    int step = 0;
    double degrees = 0;
};

// Parses a script; errors name the offending item.
Result<std::vector<HeadingChange>> heading_script_parse(const std::string& text);

// The target heading at `step` (0 before the script starts). Allocates nothing.
double heading_at(const std::vector<HeadingChange>& script, int step);

// The target heading of every step, for `steps` steps.
std::vector<double> heading_sequence(const std::vector<HeadingChange>& script, int steps);

}  // namespace tdbn
