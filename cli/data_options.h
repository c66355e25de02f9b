#pragma once
// The data description on the command line, for `train` and `experiment`:
//   --skeleton FILE.asf  --gait NAME=A.amc,B.amc (repeatable, in control order)
//   --held-out NAME=C.amc,...  --seed-clip FILE.amc  --rig ROLE=JOINT (repeatable)
// Names are relative to --data unless absolute. Giving --gait describes a new data set: the
// configuration's gaits, held-out clips and seed clip are all replaced (the seed clip becomes
// the first clip of the first gait unless --seed-clip says otherwise).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "gait/gait_config.h"

namespace tdbn::cli {

struct DataOptions {
    std::string skeleton, seed_clip;
    std::vector<std::string> gaits, held_out;  // "NAME=A,B" each
    std::vector<std::string> rig;              // "ROLE=JOINT" each, over the data's "rig"

    // Adds the options to `command`.
    void add_to(CLI::App& command);
    // Applies the options given to `config`; errors name the option and what was wrong.
    Status apply(GaitConfig& config) const;
};

// The configuration file at `path` (the built-in reference when empty) with `options` applied.
Result<GaitConfig> config_with_options(const std::string& path, const DataOptions& options);

}  // namespace tdbn::cli
