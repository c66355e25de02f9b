#pragma once
// The data description as `tdbn train` and `tdbn experiment` take it on top of a configuration
// (and the Python module's tdbn.train): a skeleton, gaits with their training clips ("NAME=A,B",
// in control order), held-out clips of a gait and the seed clip. Names are relative to the data
// folder unless absolute. Giving gaits describes a new data set: the configuration's gaits,
// held-out clips and seed clip are all replaced (the seed clip becomes the first clip of the
// first gait unless seed_clip says otherwise). Clip names may be globs ("walk_*.bvh"); with BVH
// clips and no skeleton given, the skeleton is the first clip's hierarchy.

#include <string>
#include <vector>

#include "gait/gait_config.h"
#include "gait/gait_training.h"

namespace tdbn {

struct DataOptions {
    std::string skeleton, seed_clip;
    std::vector<std::string> gaits, held_out;  // "NAME=A,B" each; held_out also "P_{gait}_*.bvh"
    std::string labels;                        // "P_{gait}_{style}_*.bvh" (gait/clip_labels.h)
    std::vector<std::string> styles;           // the style vocabulary, in control order
    std::vector<std::string> rig;              // "ROLE=JOINT" each, over the data's "rig"
    std::string bvh_unit;                      // metres per BVH unit, as typed; empty: the config's
    std::string angles;                        // "auto", "euler" or "relative"; empty: the config's

    // Applies the options given to `config`; errors name the option as the command line does
    // (--skeleton, --gait, --held-out, --seed-clip, --rig, --bvh-unit, --angles, --labels,
    // --style) and what was wrong. Giving labels without gaits describes a new data set, as
    // giving gaits does.
    Status apply(GaitConfig& config) const;
};

// The configuration file at `path` (the built-in reference when empty) with `options` applied
// and its labels, if any, read from the data folder `data_dir` (gait/clip_labels.h).
Result<GaitConfig> config_with_options(const std::string& path, const DataOptions& options,
                                       const std::string& data_dir);

}  // namespace tdbn
