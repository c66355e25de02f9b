#pragma once
// Gait command scripts: "walk@0,run@100,walk@200" — a command (walk = 0, run = 1, or a blend
// value in [0, 1]) and the step from which it holds. Steps must increase; the first is at 0.

#include <string>
#include <vector>

#include "core/result.h"

namespace tdbn {

struct CommandChange {
    int step = 0;
    double value = 0.0;  // 0 walk, 1 run
};

// Parses a script; errors name the offending item.
Result<std::vector<CommandChange>> command_script_parse(const std::string& text);

// The command in force at `step`.
double command_at(const std::vector<CommandChange>& script, int step);

}  // namespace tdbn
