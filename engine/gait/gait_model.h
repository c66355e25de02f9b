#pragma once
// A trained gait model: the network plus everything needed to turn its output into motion
// without the training data (skeleton, feature layout, normaliser, seed history), and its
// provenance. Saved as a .tdbn file (models/model_file.h) with these tensors:
//   rbm.<p>.W / .b / .c          layer-1 RBM of part p (f32)
//   top.A / .W / .b (clamped), top.A / .B / .V / .b / .c (free)   (f32)
//   normaliser.mean / .sd        per feature (f64)
//   decode.fill                  a full skeleton frame for unmodelled channels (f64)
//   seed.features                raw features of the seed clip's history frames (f64)
// and metadata keys: "kind" = "tdbn-gait", "variant", "seed", "gaits" (names in control order;
// format 2 on, format 1 files are the paper's walk and run), "styles" (when the model has a
// style axis: names in control order after the gaits'), "config" (full), "skeleton",
// "parts", "provenance" ({"threads", "training_files": [{file, gait, frames, sha256}]}), "fps",
// "frame_step", "top_mode", "label_units" (per control channel), "history",
// "feature_temperature", "created_by". top.W has label_units * (gaits - 1 + styles - 1) columns
// (styles - 1 only with styles).

#include <nlohmann/json.hpp>
#include <string>

#include "features/pose_features.h"
#include "gait/gait_config.h"
#include "mocap/skeleton.h"
#include "models/model_file.h"
#include "models/tdbn.h"

namespace tdbn {

// The span over which a clip's heading rate is averaged into the turn a model with a learned turn
// is conditioned on (seconds; about a stride, so the sway of each step averages out).
inline constexpr double kTurnSmoothingSeconds = 1.0;

struct GaitModel {
    Skeleton skeleton;
    FeatureLayout layout;
    Normaliser normaliser;
    Eigen::VectorXd fill;           // skeleton channel values for unmodelled channels
    Eigen::MatrixXd seed_features;  // feature_count x history: raw seed frames, oldest first
    Tdbn network;
    GaitVocabulary gaits;   // in control order (gait/gait_vocabulary.h)
    GaitVocabulary styles;  // in control order after the gaits'; empty: no style axis
    GaitConfig config;
    Variant variant = Variant::kOriginal;
    std::uint64_t seed = 0;
    double fps = 120.0;  // rate of the training data; the model steps at fps / frame_step
    nlohmann::json provenance = nlohmann::json::object();  // training files, threads, ...

    double step_rate() const { return fps / network.top.frame_step; }
    // The temporal layer's control channels: the gaits', then the styles'.
    int control_count() const {
        return command_control_count(gaits.count(), styles.count(), config.turn_input);
    }
    // The control values of `command` (control_count of them) into `controls`; no allocation.
    void command_controls(const GaitCommand& command, Vec& controls) const {
        tdbn::command_controls(command, gaits.count(), styles.count(), controls, config.turn_input);
    }
    // With a learned turn, the controls of every frame of a clip under `command` whose raw
    // features (layout order, a column per frame at fps) are `raw`: the turn the clip makes at
    // each frame (its heading rate over kTurnSmoothingSeconds) in place of the command's.
    // Empty without one (the command's controls hold for every frame).
    Mat clip_controls(const GaitCommand& command, const Eigen::MatrixXd& raw) const;
};

ModelFileContents gait_model_to_file(const GaitModel& model);
Result<GaitModel> gait_model_from_file(const ModelFileContents& contents,
                                       const std::string& source);

Status gait_model_save(const std::string& path, const GaitModel& model, bool overwrite);
Result<GaitModel> gait_model_load(const std::string& path);

// Skeleton <-> JSON (for model metadata).
nlohmann::json skeleton_to_json(const Skeleton& skeleton);
Result<Skeleton> skeleton_from_json(const nlohmann::json& j, const std::string& source);

}  // namespace tdbn
