#pragma once
// The data description on the command line, for `train` and `experiment`:
//   --skeleton FILE.asf  --gait NAME=A.amc,B.amc (repeatable, in control order)
//   --held-out NAME=C.amc,...  --seed-clip FILE.amc
// Names are relative to --data unless absolute. Giving --gait describes a new data set: the
// configuration's gaits, held-out clips and seed clip are all replaced (the seed clip becomes
// the first clip of the first gait unless --seed-clip says otherwise).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "gait/gait_config.h"
#include "gait/gait_training.h"

namespace tdbn::cli {

struct DataOptions {
    std::string skeleton, seed_clip;
    std::vector<std::string> gaits, held_out;  // "NAME=A,B" each

    // Adds the options to `command`.
    void add_to(CLI::App& command);
    // Applies the options given to `config`; errors name the option and what was wrong.
    Status apply(GaitConfig& config) const;
};

// Ok when the data folder's path, the skeleton's joint names and the clips' paths are UTF-8 (a
// model file stores them as text); errors name the path or the skeleton file and the joint.
Status training_names_utf8(const std::string& data_dir, const GaitConfig& config,
                           const TrainingSet& set);

// The configuration file at `path` (the built-in reference when empty) with `options` applied.
Result<GaitConfig> config_with_options(const std::string& path, const DataOptions& options);

}  // namespace tdbn::cli
