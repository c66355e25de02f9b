#pragma once
// From a data folder and a configuration to a trained GaitModel: load the skeleton and the clips
// of every gait, turn them into normalised features, train the TDBN, bundle the result.

#include <string>
#include <vector>

#include "gait/gait_config.h"
#include "gait/gait_model.h"
#include "mocap/motion.h"

namespace tdbn {

// Clips of several gaits, read for one skeleton.
struct ClipSet {
    std::vector<Motion> motions;
    std::vector<std::string> files;   // as named in the config
    std::vector<std::string> sha256;  // of each file's bytes
    std::vector<int> gait;            // index into the vocabulary, per clip
    std::vector<int> style;           // index into the styles, per clip; may be empty without

    int size() const { return static_cast<int>(motions.size()); }
    // The style of clip `i` (0 when no styles are given).
    int style_of(int i) const { return style.empty() ? 0 : style[static_cast<std::size_t>(i)]; }
    // The clips of gait `g`.
    std::vector<Motion> of_gait(int g) const;
};

struct TrainingSet {
    Skeleton skeleton;            // with the data description's rig
    std::vector<BodyPart> parts;  // the configuration's, or the rig's when it names none
    GaitVocabulary gaits;
    GaitVocabulary styles;  // empty: no style axis
    ClipSet clips;          // the training clips, gait by gait
    Motion seed_clip;       // its frames config.data.seed_frames seed the generator
    std::vector<std::string>
        warnings;  // clips that do not fit the skeleton (mocap/skeleton_stats.h)
};

// `name` as a path: itself when absolute, else inside `dir`.
std::string data_path(const std::string& dir, const std::string& name);

// Reads `config.data` from `dir`. Every error names the file and the configuration key (and
// command-line option) it came from; clips that do not fit the skeleton become warnings; a data
// folder, joint name or clip name that is not UTF-8 (a model stores them as text) is refused.
// Without configured parts, a skeleton whose rig lacks the roles of the body parts is refused.
Result<TrainingSet> training_set_load(const std::string& dir, const GaitConfig& config);

// The held-out clips of every gait (config.data.gaits[].held_out), for `skeleton`; empty when
// the configuration names none.
Result<ClipSet> held_out_load(const std::string& dir, const GaitConfig& config,
                              const Skeleton& skeleton);

// Trains one variant. `threads` workers; the same seed and threads give a byte-identical model.
// `monitor`: the epochs whose monitoring figures are computed (models/rbm.h; every one by default).
Result<GaitModel> gait_train(const TrainingSet& set, const GaitConfig& config, Variant variant,
                             std::uint64_t seed, int threads, const TrainingProgress& progress,
                             TrainingCurves* curves, MonitorEpochs monitor = {});

}  // namespace tdbn
