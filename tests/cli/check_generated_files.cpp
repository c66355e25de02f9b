// For cli_smoke.sh: the files `tdbn generate` wrote hold the motion the engine generates from the
// same model and command script (AMC and CSV values exactly, BVH values exactly as converted and
// joint positions to 0.01 mm; see support/exported_motion.h).
//   check_generated_files MODEL COMMANDS STEPS BVH AMC CSV      exit 0 when all hold, else 1
#include <cstdio>
#include <string>

#include "support/exported_motion.h"
#include "synthesis/command_script.h"
#include "synthesis/gait_generator.h"

int main(int argc, char** argv) {
    if (argc != 7) {
        std::fprintf(stderr, "usage: %s MODEL COMMANDS STEPS BVH AMC CSV\n", argv[0]);
        return 1;
    }
    auto model = tdbn::gait_model_load(argv[1]);
    const int steps = std::atoi(argv[3]);
    if (!model || steps < 1) {
        std::fprintf(stderr, "check_generated_files: bad model or step count\n");
        return 1;
    }
    auto script = tdbn::command_script_parse(argv[2], model.value().gaits);
    if (!script) {
        std::fprintf(stderr, "check_generated_files: bad model, script or step count\n");
        return 1;
    }
    const std::vector<tdbn::GaitCommand> commands = tdbn::command_sequence(script.value(), steps);
    const tdbn::GaitModel& m = model.value();
    const tdbn::Motion motion = tdbn::generate_motion(m, commands);
    int failures = 0;
    for (const std::string& problem :
         {tdbn::test::bvh_file_check(argv[4], m.skeleton, motion, 0.01),
          tdbn::test::amc_file_check(argv[5], m.skeleton, motion),
          tdbn::test::csv_file_check(argv[6], m.skeleton, motion, m.gaits, commands)})
        if (!problem.empty()) {
            std::fprintf(stderr, "%s\n", problem.c_str());
            ++failures;
        }
    std::printf("check_generated_files: %d steps of %d channels compared in %s, %s and %s: %s\n",
                steps, m.skeleton.channel_count(), argv[4], argv[5], argv[6],
                failures ? "DIFFERENT" : "the generated motion");
    return failures ? 1 : 0;
}
