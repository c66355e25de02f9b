#pragma once
// The data description on the command line, for `train` and `experiment` (gait/data_options.h):
//   --skeleton FILE.asf  --gait NAME=A.amc,B.amc (repeatable, in control order)
//   --held-out NAME=C.amc,...  --seed-clip FILE.amc  --rig ROLE=JOINT (repeatable)

#include <CLI/CLI.hpp>

#include "gait/data_options.h"

namespace tdbn::cli {

// Adds the options to `command`, filling `options`.
void add_data_options(CLI::App& command, DataOptions& options);

}  // namespace tdbn::cli
