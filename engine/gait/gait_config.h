#pragma once
// The whole configuration of a training run (configs/paper.json holds the reference values):
// data split, body parts, both layers' schemes, SESM constants and generation settings.
// Parsing is strict: unknown keys and impossible values are errors naming the key.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/result.h"
#include "features/pose_features.h"
#include "models/tdbn.h"

namespace tdbn {

struct DataConfig {
    std::string skeleton = "35.asf";
    double fps = 120.0;
    std::vector<std::string> walk = {"35_01.amc", "35_02.amc", "35_03.amc", "35_04.amc", "35_05.amc"};
    std::vector<std::string> run = {"35_17.amc", "35_18.amc", "35_20.amc", "35_21.amc", "35_22.amc"};
    std::vector<std::string> held_out_walk = {"35_06.amc", "35_07.amc", "35_08.amc", "35_09.amc",
                                              "35_10.amc", "35_11.amc", "35_12.amc", "35_13.amc"};
    std::vector<std::string> held_out_run = {"35_23.amc"};
};

struct GenerationConfig {
    Real temperature = 0.6f;
    std::string seed_clip = "35_02.amc";
    std::vector<int> seed_frames = {0, 3, 6};
};

struct GaitConfig {
    DataConfig data;
    std::vector<BodyPart> parts = body_parts_reference();
    double sd_guard = 1e-6;
    // Extension (method.md section 2), off in the reproduction: root-motion channels appended to
    // the part holding the root, so the generated character travels.
    bool root_motion = false;
    TdbnConfig model;
    GenerationConfig generation;
};

// Parses a configuration; keys left out keep their reference defaults.
Result<GaitConfig> gait_config_parse(const nlohmann::json& j, const std::string& source);
Result<GaitConfig> gait_config_load(const std::string& path);
// Full JSON form (every key), as stored in model files.
nlohmann::json gait_config_to_json(const GaitConfig& config);

}  // namespace tdbn
