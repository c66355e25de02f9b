// `tdbn generate`: run a trained model under a command script; write BVH, AMC and/or CSV.
#include <cstdio>

#include "commands.h"
#include "core/atomic_file.h"
#include "core/bundled_data.h"
#include "metrics/foot_contact.h"
#include "mocap/amc_io.h"
#include "mocap/motion_convert.h"
#include "option_checks.h"
#include "synthesis/locomotion.h"
#include "synthesis/motion_csv.h"
#include "synthesis/script_generation.h"

namespace tdbn::cli {
namespace {

struct GenerateArgs {
    std::string model, commands, out, amc,
        csv;                               // commands: empty = the model's first two gaits, 0-1-0
    std::string travel, headings = "0@0";  // travel: empty = the model's default
    std::string turns;
    bool no_ik = false;
    int steps = 300;
    double bvh_unit_m = 0.01;
    bool force = false;
    const CLI::Option *commands_option = nullptr, *travel_option = nullptr;
};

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
    auto path = model_path_resolve(a.model, TDBN_BUILD_TREE_MODELS_DIR);
    if (!path) return report_error(path.error().message);
    auto model = gait_model_load(path.value());
    if (!model) return report_error(model.error().message);
    const GaitModel& m = model.value();
    ScriptGenerationOptions options;
    options.commands = a.commands;
    options.headings = a.headings;
    options.turns = a.turns;
    options.travel = a.travel;
    options.foot_ik = !a.no_ik;
    options.steps = a.steps;
    auto generated = script_generate(m, options, a.model);
    if (!generated) return report_error(generated.error().message);
    const Motion& motion = generated.value().motion;
    const std::vector<GaitCommand>& commands = generated.value().commands;
    const LocomotionOptions& walk = generated.value().locomotion;
    // Every output goes to its temporary first; they appear together or not at all.
    FileTransaction outputs(a.force);
    if (!a.out.empty()) {
        auto bvh_text = motion_bvh_text(m.skeleton, motion, a.bvh_unit_m);
        if (!bvh_text) return report_error(a.model + ": " + bvh_text.error().message);
        if (auto st = outputs.add(a.out, bvh_text.value()); !st)
            return report_error(st.error().message);
    }
    if (!a.amc.empty()) {
        auto amc_text = motion_amc_text(m.skeleton, motion);
        if (!amc_text) return report_error(a.amc + ": " + amc_text.error().message);
        if (auto st = outputs.add(a.amc, amc_text.value()); !st)
            return report_error(st.error().message);
    }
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
    cmd->add_option("--model", a->model,
                    "Trained model (.tdbn), or a bundled model's name (original, r, s, rs, "
                    "original_root_motion)")
        ->required();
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
           "(edited at a bounded rate; a model with a learned turn is asked the turn)")
        ->capture_default_str();
    cmd->add_option(
        "--turn", a->turns,
        "Turn-rate script of a model with a learned turn: degrees per second from the "
        "given step, e.g. 0@0,45@100 (the model turns itself; --heading is then unused)");
    cmd->add_flag("--no-ik", a->no_ik, "Do not plant the feet (no leg IK)");
    cmd->add_flag("--force", a->force, "Overwrite existing outputs");
    cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace tdbn::cli
