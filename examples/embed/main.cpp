// tdbn-embed [MODEL.tdbn] [COMMANDS] [STEPS]: loads a model (default: the install's bundled
// original.tdbn), steps it under a command script (default walk@0,run@100,walk@200; 300 steps)
// with the character on the ground, and prints the root height (root.TY, the skeleton's units)
// of every step, as `tdbn generate --csv` records it:
//   step,root.TY
//   0,17.03...
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "gait/gait_model.h"
#include "synthesis/command_script.h"
#include "synthesis/gait_generator.h"
#include "synthesis/locomotion.h"

namespace {

int fail(const std::string& message) {
    std::fprintf(stderr, "tdbn-embed: error: %s\n", message.c_str());
    return 1;
}

// The shortest text that reads back as `v`.
std::string shortest(double v) {
    char buf[32];
    const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
    return std::string(buf, end);
}

}  // namespace

int main(int argc, char** argv) {
    const std::string path = argc > 1 ? argv[1] : TDBN_MODELS_DIR "/original.tdbn";
    const std::string text = argc > 2 ? argv[2] : "walk@0,run@100,walk@200";
    const int steps = argc > 3 ? std::atoi(argv[3]) : 300;
    if (steps < 1 || steps > 100000) return fail("steps: give 1..100000");

    auto model = tdbn::gait_model_load(path);
    if (!model) return fail(model.error().message);
    const tdbn::GaitModel& m = model.value();
    auto script = tdbn::command_script_parse(text, m.gaits);
    if (!script) return fail(script.error().message);
    tdbn::LocomotionOptions options;
    options.travel = tdbn::travel_mode_default(m);
    auto placed = tdbn::Locomotion::create(m, options);
    if (!placed) return fail(placed.error().message);
    tdbn::Locomotion& ground = placed.value();
    const int root_y = m.skeleton.find_channel("root.TY");
    if (root_y < 0) return fail(path + ": the skeleton has no root.TY channel");

    // What a game loop does each tick: one model step, then the body placed on the ground.
    tdbn::GaitGenerator generator(m);
    std::vector<double> frame(static_cast<std::size_t>(m.skeleton.channel_count()));
    std::printf("step,root.TY\n");
    for (int t = 0; t < steps; ++t) {
        generator.step(tdbn::command_at(script.value(), t));
        if (t == 0) {
            ground.reset(generator.frame());
            ground.set_target_heading(ground.heading());
        }
        ground.apply(generator.frame(), 1.0 / m.step_rate(), frame);
        std::printf("%d,%s\n", t, shortest(frame[static_cast<std::size_t>(root_y)]).c_str());
    }
    return 0;
}
