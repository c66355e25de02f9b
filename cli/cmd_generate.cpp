// `tdbn generate`: run a trained model under a command script; write BVH, AMC and/or CSV.
#include <cmath>
#include <cstdio>

#include "commands.h"
#include "core/atomic_file.h"
#include "metrics/foot_contact.h"
#include "mocap/amc_io.h"
#include "mocap/motion_convert.h"
#include "option_checks.h"
#include "synthesis/command_script.h"
#include "synthesis/gait_generator.h"
#include "synthesis/heading_script.h"
#include "synthesis/locomotion.h"
#include "synthesis/motion_csv.h"

namespace tdbn::cli {
namespace {

struct GenerateArgs {
    std::string model, commands, out, amc,
        csv;                               // commands: empty = the model's first two gaits, 0-1-0
    std::string travel, headings = "0@0";  // travel: empty = the model's default
    bool no_ik = false;
    int steps = 300;
    double bvh_unit_m = 0.01;
    bool force = false;
    const CLI::Option *commands_option = nullptr, *travel_option = nullptr;
};

// "step S, channel C" of the first value that is not finite, or "".
std::string first_non_finite(const Skeleton& s, const Motion& m) {
    if (m.values.allFinite()) return "";
    for (int f = 0; f < m.frame_count(); ++f)
        for (int c = 0; c < m.channel_count(); ++c)
            if (!std::isfinite(m.values(c, f)))
                return "step " + std::to_string(f) + ", channel " + s.channel_label(c);
    return "";
}

int run(const GenerateArgs& a) {
    // Given empty is a mistake, not the default (as for --heading).
    if (a.commands_option->count() > 0 && a.commands.empty())
        return report_error("--commands: an empty script (leave the option out for the default)");
    if (a.travel_option->count() > 0 && a.travel.empty())
        return report_error("--travel: empty (feet, model or none)");
    if (a.out.empty() && a.amc.empty() && a.csv.empty())
        return report_error("nothing to write: give --out, --amc or --csv");
    if (auto st = outputs_allowed({a.out, a.amc, a.csv}, a.force); !st)
        return report_error(st.error().message);
    auto model = gait_model_load(a.model);
    if (!model) return report_error(model.error().message);
    const GaitModel& m = model.value();
    const std::string& g0 = m.gaits.names[0];
    const std::string text =
        a.commands.empty() ? g0 + "@0," + m.gaits.names[1] + "@100," + g0 + "@200" : a.commands;
    auto script = command_script_parse(text, m.gaits);
    if (!script) return report_error("--commands: " + script.error().message);
    const std::vector<GaitCommand> commands = command_sequence(script.value(), a.steps);
    auto heading_script = heading_script_parse(a.headings);
    if (!heading_script) return report_error("--heading: " + heading_script.error().message);
    LocomotionOptions walk;
    walk.travel = travel_mode_default(m);
    if (!a.travel.empty() && !travel_mode_parse(a.travel, walk.travel))
        return report_error("--travel: unknown mode '" + a.travel + "' (feet, model or none)");
    walk.foot_ik = !a.no_ik;
    const Motion generated = generate_motion(m, commands);
    if (const std::string bad = first_non_finite(m.skeleton, generated); !bad.empty())
        return report_error(a.model + ": the model generates a value that is not finite (" + bad +
                            "): its parameters are out of range (no output written)");
    // --travel none --no-ik: the generator's own output, untouched.
    auto placed =
        walk.travel == TravelMode::kNone && !walk.foot_ik
            ? Result<Motion>(generated)
            : locomote(m, generated, heading_sequence(heading_script.value(), a.steps), walk);
    if (!placed) return report_error(placed.error().message);
    const Motion& motion = placed.value();
    // Every output goes to its temporary first; they appear together or not at all.
    FileTransaction outputs(a.force);
    if (!a.out.empty()) {
        auto bvh = bvh_from_acclaim(m.skeleton, motion, a.bvh_unit_m);
        if (!bvh) return report_error(a.model + ": " + bvh.error().message);
        auto bvh_text = bvh_format(bvh.value().skeleton, bvh.value().motion);
        if (!bvh_text) return report_error(a.out + ": " + bvh_text.error().message);
        if (auto st = outputs.add(a.out, bvh_text.value()); !st)
            return report_error(st.error().message);
    }
    if (!a.amc.empty())
        if (auto st = outputs.add(a.amc, amc_format(m.skeleton, motion)); !st)
            return report_error(st.error().message);
    if (!a.csv.empty())
        if (auto st = outputs.add(a.csv, motion_csv_format(m.skeleton, motion, m.gaits, commands));
            !st)
            return report_error(st.error().message);
    if (auto st = outputs.commit(); !st) return report_error(st.error().message);
    std::printf("generated %d steps at %g Hz (variant %s, travel %s%s", a.steps, motion.fps,
                variant_name(m.variant), travel_mode_name(walk.travel),
                walk.foot_ik ? ", feet planted" : "");
    if (walk.travel != TravelMode::kNone)
        std::printf(": %.2f m/s net",
                    ground_speed(m.skeleton, motion, 0, motion.frame_count() - 1));
    std::printf(")\n");
    return 0;
}

}  // namespace

void register_generate(CLI::App& app, int& exit_code) {
    auto a = std::make_shared<GenerateArgs>();
    CLI::App* cmd =
        app.add_subcommand("generate", "Generate motion from a trained model and a command script");
    cmd->add_option("--model", a->model, "Trained model (.tdbn)")->required();
    a->commands_option = cmd->add_option(
        "--commands", a->commands,
        "Command script of the model's gaits, e.g. walk@0,run@100,walk:0.5+run:0.5@200 "
        "(default: its first gait, the "
        "second from step 100, the first again from step 200)");
    cmd->add_option("--steps", a->steps, "Model steps to generate (1..100000)")
        ->check(bounded(1, kMaxSteps, true))
        ->capture_default_str();
    cmd->add_option("--out", a->out, "BVH output");
    cmd->add_option("--amc", a->amc, "AMC output (for the model's skeleton)");
    cmd->add_option("--csv", a->csv, "CSV output");
    cmd->add_option("--bvh-unit", a->bvh_unit_m,
                    "Metres per BVH unit (0.01: centimetres; 1e-6..1000)")
        ->check(bounded(kMinUnitMetres, kMaxUnitMetres));
    a->travel_option = cmd->add_option(
        "--travel", a->travel,
        "feet (in place models travel by their planted feet), model (root-motion channels) or none "
        "(default: model for root-motion models, feet otherwise)");
    cmd->add_option(
           "--heading", a->headings,
           "Heading script: target heading in degrees from the given step, e.g. 0@0,90@150 "
           "(turning is edited, at a bounded rate, not learned)")
        ->capture_default_str();
    cmd->add_flag("--no-ik", a->no_ik, "Do not plant the feet (no leg IK)");
    cmd->add_flag("--force", a->force, "Overwrite existing outputs");
    cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace tdbn::cli
