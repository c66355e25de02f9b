#pragma once
// Motion from a trained model under a command script and a heading script, placed on the ground
// by locomotion (synthesis/locomotion.h): what `tdbn generate` writes and what the Python module's
// Model.generate returns.

#include <string>
#include <vector>

#include "gait/gait_model.h"
#include "synthesis/locomotion.h"

namespace tdbn {

// The largest turn rate a script may ask, degrees per second.
inline constexpr double kMaxTurnRate = 360;

struct ScriptGenerationOptions {
    std::string commands;          // empty: the model's first gait, the second from step 100,
                                   // the first again from step 200
    std::string headings = "0@0";  // heading script (synthesis/heading_script.h)
    // Turn-rate script of a model with a learned turn: degrees per second from a step, e.g.
    // "0@0,45@100" (the syntax of a heading script; |rate| <= kMaxTurnRate). Given, the heading
    // script is not used; empty: the model is steered along the heading script by its learned
    // turn (Locomotion::learned_turn_rate). A model without one is turned by the locomotion.
    std::string turns;
    std::string travel;  // "feet", "model", "none"; empty: travel_mode_default
    bool foot_ik = true;
    int steps = 300;
};

struct ScriptGeneration {
    Motion motion;                      // one frame per step, at the model's step rate
    std::vector<GaitCommand> commands;  // the command of each step
    LocomotionOptions locomotion;       // the travel mode and foot IK used
};

// The command script text `options` stands for, for `model`.
std::string script_generation_commands(const GaitModel& model,
                                       const ScriptGenerationOptions& options);

// Runs `model` for options.steps steps (at least 1; the caller bounds it) under the scripts.
// Errors name the options as `tdbn generate` does ("--commands: ...") and, when the model
// generates a value that is not finite, `model_name`. Deterministic.
Result<ScriptGeneration> script_generate(const GaitModel& model,
                                         const ScriptGenerationOptions& options,
                                         const std::string& model_name);

}  // namespace tdbn
