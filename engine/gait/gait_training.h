#pragma once
// From a data folder and a configuration to a trained GaitModel: load the skeleton and the
// walk/run files, turn them into normalised features, train the TDBN, bundle the result.

#include <string>
#include <vector>

#include "gait/gait_config.h"
#include "gait/gait_model.h"
#include "mocap/motion.h"

namespace tdbn {

struct TrainingSet {
    Skeleton skeleton;
    std::vector<Motion> motions;
    std::vector<std::string> files;   // as named in the config
    std::vector<std::string> sha256;
    std::vector<Real> labels;         // 0 walk, 1 run
    Motion seed_clip;
};

// Reads `config.data` from `dir`; every error names the file.
Result<TrainingSet> training_set_load(const std::string& dir, const GaitConfig& config);

// Reads any list of AMC files of `dir` for `skeleton` (for held-out evaluation).
Result<std::vector<Motion>> motions_load(const std::string& dir, const std::vector<std::string>& files,
                                         const Skeleton& skeleton, double fps);

// Trains one variant. `threads` workers; the same seed and threads give a byte-identical model.
Result<GaitModel> gait_train(const TrainingSet& set, const GaitConfig& config, Variant variant,
                             std::uint64_t seed, int threads, const TrainingProgress& progress,
                             TrainingCurves* curves);

}  // namespace tdbn
