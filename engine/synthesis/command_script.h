#pragma once
// Gait command scripts: "walk@0,run@100,walk@200", a command and the step from which it holds.
// Steps must increase; the first is at 0. A command is a gait of the model's vocabulary by name
// ("jog@40"), a blend of several ("walk:0.25+run:0.75@80", weights normalised; "walk+run" is
// half and half), or, for a two-gait model, a number in [0, 1]: the weight of the second gait
// ("0.5@300", as earlier versions read it with walk 0 and run 1). A model with styles takes them
// in the same command: "walk+exhausted@0", "walk:0.5+run:0.5+normal@200",
// "run+active:0.7+youthful:0.3@300" (the gait and the style weights are each normalised; a command
// that names no style is the first style).

#include <string>
#include <vector>

#include "core/result.h"
#include "gait/gait_vocabulary.h"

namespace tdbn {

struct CommandChange {
    int step = 0;
    GaitCommand command;
};

// Parses a script for `vocabulary` and `styles` (none by default); errors name the offending item
// and the gaits (and styles) there are.
Result<std::vector<CommandChange>> command_script_parse(const std::string& text,
                                                        const GaitVocabulary& vocabulary,
                                                        const GaitVocabulary& styles = {});

// The command in force at `step`.
GaitCommand command_at(const std::vector<CommandChange>& script, int step);

// The command of every step of a script, for `steps` steps.
std::vector<GaitCommand> command_sequence(const std::vector<CommandChange>& script, int steps);

}  // namespace tdbn
