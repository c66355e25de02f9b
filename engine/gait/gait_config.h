#pragma once
// The whole configuration of a training run (configs/paper.json holds the reference values):
// the data description (skeleton, gaits and their clips, held-out clips, seed clip), body parts,
// both layers' schemes, SESM constants and generation settings.
// Parsing is strict: unknown keys and impossible values are errors naming the key.
// A "data" section describes a data set as a whole: what it leaves out takes the data-derived
// default (no held-out clips, the first clip of the first gait as seed), never subject 35's files.
// The two-gait form of earlier versions ("walk", "run", "held_out_walk", "held_out_run",
// "generation.seed_clip", "generation.seed_frames") is still read. "data.rig" names the joints
// of roles the skeleton's names do not give (mocap/rig.h).

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "features/pose_features.h"
#include "gait/gait_vocabulary.h"
#include "models/tdbn.h"

namespace tdbn {

// One gait of the data: its name, the clips it is trained on and, optionally, clips held out for
// evaluation (file names relative to the data folder, or absolute).
struct GaitClips {
    std::string name;
    std::vector<std::string> clips, held_out;
};

// The data description: which files, which gaits, where generation starts.
struct DataConfig {
    std::string skeleton = "35.asf";
    double fps = 120.0;  // the clips' rate for the model: AMC files are read at it, BVH resampled
    double bvh_unit = 0.01;  // metres per BVH length unit (centimetres, as most BVH files)
    // In control order: gait 0 is the one all control units at 0 encode (gait/gait_vocabulary.h).
    std::vector<GaitClips> gaits = {
        {"walk",
         {"35_01.amc", "35_02.amc", "35_03.amc", "35_04.amc", "35_05.amc"},
         {"35_06.amc", "35_07.amc", "35_08.amc", "35_09.amc", "35_10.amc", "35_11.amc", "35_12.amc",
          "35_13.amc"}},
        {"run", {"35_17.amc", "35_18.amc", "35_20.amc", "35_21.amc", "35_22.amc"}, {"35_23.amc"}}};
    // The clip whose first frames seed the generator's history; empty: the first clip of gait 0.
    std::string seed_clip = "35_02.amc";
    // Raw frames of the seed clip, oldest first (layer2.history of them); empty: 0, frame_step,
    // 2 frame_step, ...
    std::vector<int> seed_frames = {0, 3, 6};
    // Roles named to joints ("rig": {"left_ankle": "Foot_L"}), over those found by name.
    std::vector<RoleAssignment> rig;
    // A file-name pattern that labels clips ("dataset-2_{gait}_{style}_*.bvh", gait/clip_labels.h):
    // gaits listed without clips, and gaits and styles not listed, are read from the data folder
    // by it. Empty: clips are listed gait by gait.
    std::string labels;
    // The styles, in control order (style 0 is all style channels at 0); empty: no style axis.
    std::vector<std::string> styles;
    // Held-out clips as label patterns ("dataset-2_{gait}_{style}_00[12].bvh"), each clip held out
    // of the gait its name gives.
    std::vector<std::string> held_out_labels;

    GaitVocabulary vocabulary() const;
    GaitVocabulary style_vocabulary() const { return {styles}; }
    // The seed clip actually used (seed_clip, or the first clip of gait 0).
    const std::string& seed_clip_or_default() const;
    // The seed frames actually used for a model of `history` steps `frame_step` raw frames apart.
    std::vector<int> seed_frames_or_default(int history, int frame_step) const;
};

struct GenerationConfig {
    Real temperature = 0.6f;
};

struct GaitConfig {
    DataConfig data;
    // Empty: the five parts of the skeleton's rig (body_parts_from_rig).
    std::vector<BodyPart> parts;
    double sd_guard = 1e-6;
    // Extension (method.md section 2), off in the reproduction: root-motion channels appended to
    // the part holding the root, so the generated character travels.
    bool root_motion = false;
    // Extension, off in the reproduction: a learned turn. The root's heading rate, smoothed over
    // a second, is a control channel after the gaits' and styles' (GaitCommand::turn_rate), so the
    // model is steered by asking it to turn. Needs root_motion (the heading rate is modelled).
    bool turn_input = false;
    // How rotation features hold angles (features/pose_features.h): by default the paper's Euler
    // angles on Acclaim skeletons, angles relative to each joint's mean on BVH skeletons.
    AngleEncoding angles = AngleEncoding::kAuto;
    TdbnConfig model;
    GenerationConfig generation;
};

// The reference split's training frames (the ten clips of subject 35): the windows of the
// paper's temporal-layer epoch, every frame an epoch.
inline constexpr int kReferenceTrainingFrames = 2884;

// How many times the paper's temporal-layer updates `layer2` makes on `frames` training frames:
// its windows per epoch (every frame when samples_per_epoch is 0) over the reference's. Far
// above 1, the mean-field generation can settle into a pose (docs/data.md).
double layer2_updates_over_reference(const TrainingSchedule& layer2, long frames);

// Most weights the temporal layer may hold (the reference model's has 67,500): 256 MB as floats,
// about 1 GB while training with their gradients and momenta.
inline constexpr double kMaxTopLayerWeights = 67'108'864;

// Ranges that the configuration and the model reader (gait/gait_model.cpp) share, so that every
// configuration trained on gives a model that loads: feature temperature, sd guard (the
// normaliser's), SESM gain, training and generation temperatures.
inline constexpr double kMinFeatureTemperature = 0.01, kMaxFeatureTemperature = 100;
inline constexpr double kMaxSdGuard = 1e6, kMaxSesmGain = 1e6, kMaxTemperature = 1000;

// Parses a configuration; sections left out keep their reference defaults. Every number is
// checked against its range (check the same as gait_config_validate).
Result<GaitConfig> gait_config_parse(const nlohmann::json& j, const std::string& source);

// Checks everything parsing checks (one set of rules), for a configuration assembled in code or
// from command-line options; `source` prefixes the message.
Status gait_config_validate(const GaitConfig& config, const std::string& source);
// Reads and parses a configuration file. Errors name the file and, for JSON errors, the line; a
// key given twice in one object and a number beyond the range of a double are errors.
Result<GaitConfig> gait_config_load(const std::string& path);
// gait_config_load on text already read; `source` names it in messages.
Result<GaitConfig> gait_config_parse_text(std::string_view text, const std::string& source);
// Full JSON form (every key), as stored in model files.
nlohmann::json gait_config_to_json(const GaitConfig& config);

}  // namespace tdbn
