#include "synthesis/script_generation.h"

#include <cmath>

#include "synthesis/command_script.h"
#include "synthesis/gait_generator.h"
#include "synthesis/heading_script.h"

namespace tdbn {
namespace {

// "step S, channel C" of the first value that is not finite, or "".
std::string first_non_finite(const Skeleton& s, const Motion& m) {
    if (m.values.allFinite()) return "";
    for (int f = 0; f < m.frame_count(); ++f)
        for (int c = 0; c < m.channel_count(); ++c)
            if (!std::isfinite(m.values(c, f)))
                return "step " + std::to_string(f) + ", channel " + s.channel_label(c);
    return "";
}

// A model with a learned turn steered along `headings` (degrees from its first facing, one per
// step): each step asks the turn that the locomotion's steering finds towards the target
// (Locomotion::learned_turn_rate), written into `commands`. Returns the generator's frames and,
// in `placed`, the frames on the ground.
Result<Motion> generate_steered(const GaitModel& m, std::vector<GaitCommand>& commands,
                                const std::vector<double>& headings,
                                const LocomotionOptions& options, Motion& placed) {
    auto made = Locomotion::create(m, options);
    if (!made) return made.error();
    Locomotion& steering = made.value();
    GaitGenerator generator(m);
    Motion generated;
    generated.fps = placed.fps = m.step_rate();
    const auto n = static_cast<Eigen::Index>(commands.size());
    generated.values.resize(m.skeleton.channel_count(), n);
    placed.values.resize(m.skeleton.channel_count(), n);
    double facing = 0;
    for (Eigen::Index s = 0; s < n; ++s) {
        GaitCommand& command = commands[static_cast<std::size_t>(s)];
        if (s > 0) command.turn_rate = steering.learned_turn_rate();
        generator.step(command);
        const auto frame = generator.frame();
        generated.values.col(s) = Eigen::Map<const Eigen::VectorXd>(
            frame.data(), static_cast<Eigen::Index>(frame.size()));
        if (s == 0) {
            steering.reset(frame);
            facing = steering.heading();
        }
        if (s < static_cast<Eigen::Index>(headings.size()))
            steering.set_target_heading(facing + headings[static_cast<std::size_t>(s)]);
        steering.apply(
            frame, 1.0 / m.step_rate(),
            {placed.values.col(s).data(), static_cast<std::size_t>(placed.values.rows())});
    }
    return generated;
}

}  // namespace

std::string script_generation_commands(const GaitModel& m, const ScriptGenerationOptions& o) {
    if (!o.commands.empty()) return o.commands;
    const std::string& g0 = m.gaits.names[0];
    return g0 + "@0," + m.gaits.names[1] + "@100," + g0 + "@200";
}

Result<ScriptGeneration> script_generate(const GaitModel& m, const ScriptGenerationOptions& o,
                                         const std::string& model_name) {
    auto script = command_script_parse(script_generation_commands(m, o), m.gaits, m.styles);
    if (!script) return Error{"--commands: " + script.error().message};
    ScriptGeneration out;
    out.commands = command_sequence(script.value(), o.steps);
    if (!o.turns.empty()) {
        if (!m.config.turn_input)
            return Error{
                "--turn: this model has no learned turn (train it with "
                "features.turn_input); steer it with --heading"};
        auto turns = heading_script_parse(o.turns);
        if (!turns) return Error{"--turn: " + turns.error().message};
        for (const HeadingChange& t : turns.value())
            if (!(std::fabs(t.degrees) <= kMaxTurnRate))
                return Error{"--turn: " + std::to_string(t.degrees) +
                             " degrees per second at step " + std::to_string(t.step) +
                             " is beyond +-360"};
        const std::vector<double> rate = heading_sequence(turns.value(), o.steps);
        for (int s = 0; s < o.steps; ++s)
            out.commands[static_cast<std::size_t>(s)].turn_rate = rate[static_cast<std::size_t>(s)];
    }
    auto heading_script = heading_script_parse(o.headings);
    if (!heading_script) return Error{"--heading: " + heading_script.error().message};
    LocomotionOptions& walk = out.locomotion;
    walk.travel = travel_mode_default(m);
    if (!o.travel.empty() && !travel_mode_parse(o.travel, walk.travel))
        return Error{"--travel: unknown mode '" + o.travel + "' (feet, model or none)"};
    walk.foot_ik = o.foot_ik;
    walk.edit_turn = !m.config.turn_input;
    const std::vector<double> headings = heading_sequence(heading_script.value(), o.steps);
    Motion placed;
    Motion generated;
    const bool steered = m.config.turn_input && o.turns.empty();
    if (steered) {
        auto made = generate_steered(m, out.commands, headings, walk, placed);
        if (!made) return made.error();
        generated = std::move(made).value();
    } else {
        generated = generate_motion(m, out.commands);
    }
    if (const std::string bad = first_non_finite(m.skeleton, generated); !bad.empty())
        return Error{model_name + ": the model generates a value that is not finite (" + bad +
                     "): its parameters are out of range (no output written)"};
    // --travel none --no-ik: the generator's own output, untouched.
    if (walk.travel == TravelMode::kNone && !walk.foot_ik) {
        out.motion = std::move(generated);
        return out;
    }
    if (steered) {
        out.motion = std::move(placed);
        return out;
    }
    auto on_ground = locomote(m, generated, headings, walk);
    if (!on_ground) return on_ground.error();
    out.motion = std::move(on_ground).value();
    return out;
}

}  // namespace tdbn
