#include "data_options.h"

namespace tdbn::cli {

void add_data_options(CLI::App& cmd, DataOptions& options) {
    cmd.add_option(
        "--skeleton", options.skeleton,
        "Skeleton (ASF or BVH), in --data unless absolute (default: the configuration's; "
        "with BVH clips, the first clip's)");
    cmd.add_option("--gait", options.gaits,
                   "A gait and its training clips, NAME=A.amc,B.amc or NAME='walk_*.bvh' (globs "
                   "allowed); repeat for each gait, in control order")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->expected(1);
    cmd.add_option("--held-out", options.held_out,
                   "Held-out clips of a gait, NAME=C.amc,..., or a label pattern such as "
                   "'dataset-2_{gait}_{style}_00[12].bvh' (each clip held out of the gait its "
                   "name gives); repeatable")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->expected(1);
    cmd.add_option("--labels", options.labels,
                   "Clips labelled by name, e.g. 'dataset-2_{gait}_{style}_*.bvh': the gaits "
                   "and styles (sorted, unless --gait/--style list them) and their clips are "
                   "read from --data");
    cmd.add_option("--style", options.styles,
                   "The styles, in control order (default with --labels: those the file names "
                   "give, sorted); repeatable")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->expected(1);
    cmd.add_option(
        "--seed-clip", options.seed_clip,
        "Clip whose first frames seed generation (default: the first clip of the first gait)");
    cmd.add_option("--bvh-unit", options.bvh_unit,
                   "Metres per BVH length unit (default 0.01: centimetres)");
    cmd.add_option("--angles", options.angles,
                   "Angle features: euler (the paper's), relative (to each joint's mean rotation; "
                   "no wrap) or auto (relative on BVH skeletons; the default)");
    cmd.add_option("--rig", options.rig,
                   "A joint role, ROLE=JOINT (e.g. left_ankle=Foot_L), over the roles found by "
                   "name; repeatable (tdbn info shows the roles found)")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->expected(1);
}

}  // namespace tdbn::cli
