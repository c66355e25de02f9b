// One set of rules for a configuration (gait/gait_config.h): parsing and gait_config_validate
// refuse the same values, with the model reader's ranges, before any training.
#include <doctest/doctest.h>

#include <functional>

#include "gait/gait_config.h"
#include "test_support.h"

using namespace tdbn;

namespace {

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

struct Case {
    const char* json;                      // the value as a configuration file gives it
    std::function<void(GaitConfig&)> set;  // the same value assembled in code
    const char* key;
};

}  // namespace

TEST_CASE("parsing and gait_config_validate refuse the same out-of-range values") {
    const std::vector<Case> cases = {
        {R"({"generation": {"temperature": 2000}})",
         [](GaitConfig& c) { c.generation.temperature = 2000; }, "config.generation.temperature"},
        {R"({"layer2": {"feature_temperature": 200}})",
         [](GaitConfig& c) { c.model.feature_temperature = 200; },
         "config.layer2.feature_temperature"},
        {R"({"layer2": {"feature_temperature": 0.001}})",
         [](GaitConfig& c) { c.model.feature_temperature = 0.001f; },
         "config.layer2.feature_temperature"},
        {R"({"sesm": {"gain": 1e7}})", [](GaitConfig& c) { c.model.sesm_gain = 1e7f; },
         "config.sesm.gain"},
        {R"({"layer1": {"temperature_initial": 1e5}})",
         [](GaitConfig& c) { c.model.layer1.temperature_initial = 1e5f; },
         "config.layer1.temperature_initial"},
        {R"({"features": {"sd_guard": 2e6}})", [](GaitConfig& c) { c.sd_guard = 2e6; },
         "config.features.sd_guard"},
        {R"({"layer1": {"hidden": 0}})", [](GaitConfig& c) { c.model.hidden_per_part = 0; },
         "config.layer1.hidden"},
        {R"({"layer2": {"learning_rate": 20}})",
         [](GaitConfig& c) { c.model.layer2.learning_rate = 20; }, "config.layer2.learning_rate"},
        {R"({"layer2": {"samples_per_epoch": 10000001}})",
         [](GaitConfig& c) { c.model.layer2.samples_per_epoch = 10000001; },
         "config.layer2.samples_per_epoch"},
    };
    for (const Case& k : cases) {
        CAPTURE(k.json);
        auto parsed = gait_config_parse(nlohmann::json::parse(k.json), "c.json");
        REQUIRE(!parsed.ok());
        CHECK(contains(parsed.error().message, k.key));
        GaitConfig c;
        k.set(c);
        auto checked = gait_config_validate(c, "options");
        REQUIRE(!checked.ok());
        CHECK(contains(checked.error().message, k.key));
    }
    CHECK(gait_config_validate(GaitConfig{}, "defaults").ok());
}

TEST_CASE("the temporal layer's updates are counted against the reference split's") {
    TrainingSchedule every_frame;  // samples_per_epoch 0: an epoch of every training frame
    CHECK(layer2_updates_over_reference(every_frame, kReferenceTrainingFrames) == 1.0);
    CHECK(layer2_updates_over_reference(every_frame, 525) < 0.2);
    CHECK(layer2_updates_over_reference(every_frame, 81287) ==
          doctest::Approx(28.19).epsilon(1e-3));
    TrainingSchedule fixed;
    fixed.samples_per_epoch = kReferenceTrainingFrames;
    CHECK(layer2_updates_over_reference(fixed, 81287) == 1.0);
    // The Bandai configurations keep the paper's count; the reference takes every frame.
    for (const char* name : {"bandai.json", "bandai-styles.json", "bandai-dataset1.json",
                             "bandai-dataset2.json", "bandai-dataset2-styles.json"}) {
        auto c = gait_config_load(std::string(TDBN_SOURCE_DIR) + "/configs/" + name);
        REQUIRE(c.ok());
        CAPTURE(name);
        CHECK(c.value().model.layer2.samples_per_epoch == kReferenceTrainingFrames);
    }
    auto paper = gait_config_load(std::string(TDBN_SOURCE_DIR) + "/configs/paper.json");
    REQUIRE(paper.ok());
    CHECK(paper.value().model.layer2.samples_per_epoch == 0);
}

TEST_CASE("numbers a model file cannot hold, and whole numbers with a fraction, are refused") {
    for (const char* json :
         {R"({"generation": {"temperature": 1e39}})", R"({"sesm": {"gain": 1e308}})",
          R"({"sesm": {"alpha_r": -1e39}})", R"({"layer1": {"hidden": 30.5}})",
          R"({"layer1": {"epochs": 1e10}})", R"({"generation": {"seed_frames": [0, 1.5, 3]}})"}) {
        CAPTURE(json);
        auto parsed = gait_config_parse(nlohmann::json::parse(json), "c.json");
        CHECK(!parsed.ok());
    }
    auto whole = gait_config_parse(nlohmann::json::parse(R"({"layer1": {"hidden": 30.0}})"), "c");
    CHECK(whole.ok());
}

TEST_CASE("a data description lists each clip once, seed frames in order, names in UTF-8") {
    const auto refused = [](const std::function<void(GaitConfig&)>& change, const char* part) {
        GaitConfig c;
        change(c);
        auto st = gait_config_validate(c, "options");
        REQUIRE(!st.ok());
        CHECK(contains(st.error().message, part));
    };
    refused([](GaitConfig& c) { c.data.gaits[1].clips.push_back(c.data.gaits[0].clips[0]); },
            "and in the training clips of 'run'");
    refused([](GaitConfig& c) { c.data.gaits[0].clips.push_back(c.data.gaits[0].clips[0]); },
            "twice");
    refused([](GaitConfig& c) { c.data.gaits[0].held_out.push_back(c.data.gaits[0].clips[1]); },
            "held-out clips of 'walk'");
    refused([](GaitConfig& c) { c.data.seed_frames = {0, 6, 3}; }, "increasing order");
    refused([](GaitConfig& c) { c.data.seed_frames = {0, 3, 3}; }, "increasing order");
    refused([](GaitConfig& c) { c.data.gaits[0].clips[0] = "w\xff.amc"; }, "not valid UTF-8");
    refused([](GaitConfig& c) { c.data.skeleton = "\xfe.asf"; }, "not valid UTF-8");
    for (const char* name : {"1e0", "0e0", "nan", "inf", "INF", "12", "1e999", "-5"}) {
        CAPTURE(name);
        refused([&](GaitConfig& c) { c.data.gaits[0].name = name; }, "reads as a number");
    }
    for (const char* name : {"info", "e1", "nan_walk", "run-2", "1-2"}) {
        CAPTURE(name);
        GaitConfig c;
        c.data.gaits[0].name = name;
        CHECK(gait_config_validate(c, "options").ok());
    }
}

TEST_CASE("a bone in two body parts is an error naming the file and both parts") {
    auto twice = gait_config_parse(nlohmann::json::parse(R"({"features": {"parts": [
        {"name": "trunk", "bones": ["root", "lowerback"]},
        {"name": "leg", "bones": ["root", "lfemur"]}]}})"),
                                   "c.json");
    REQUIRE(!twice.ok());
    CHECK(twice.error().message ==
          "c.json: config.features.parts: bone 'root' is listed in two body parts ('trunk' and "
          "'leg')");
}

TEST_CASE("a key given twice in one object is refused with the line of its second use") {
    const auto message = [](const std::string& text) {
        auto c = gait_config_parse_text(text, "twice.json");
        REQUIRE_FALSE(c.ok());
        return c.error().message;
    };
    // The same key in two objects is no repeat; a key's name inside a string value is no key.
    CHECK(
        gait_config_parse_text("{\"layer1\": {\"epochs\": 2},\n \"layer2\": {\"epochs\": 2}}", "a")
            .ok());
    CHECK(
        message("{\"layer1\": {\"epochs\": 2},\n \"layer2\": {\"epochs\": 2},\n \"layer1\": {}}") ==
        "twice.json:3: the key 'layer1' is given twice in one object (the second would replace "
        "the first)");
    CHECK(message("{\"data\": {\"fps\": 30, \"skeleton\": \"x \\\"fps\\\": 2.asf\",\n\n"
                  "  \"fps\": 40}}")
              .rfind("twice.json:3: the key 'fps'", 0) == 0);
}

TEST_CASE("configuration errors name the key") {
    auto unknown =
        gait_config_parse(nlohmann::json::parse(R"({"layer1": {"epochz": 3}})"), "c.json");
    REQUIRE(!unknown.ok());
    CHECK(unknown.error().message == "c.json: unknown key config.layer1.epochz");
    auto bad_lr =
        gait_config_parse(nlohmann::json::parse(R"({"layer2": {"learning_rate": -1}})"), "c.json");
    REQUIRE(!bad_lr.ok());
    CHECK(bad_lr.error().message.find("config.layer2.learning_rate") != std::string::npos);
    auto bad_type =
        gait_config_parse(nlohmann::json::parse(R"({"sesm": {"alpha_r": "big"}})"), "c.json");
    REQUIRE(!bad_type.ok());
    CHECK(bad_type.error().message.find("wrong type") != std::string::npos);
    auto seeds = gait_config_parse(
        nlohmann::json::parse(R"({"generation": {"seed_frames": [0, 3]}})"), "c.json");
    CHECK(!seeds.ok());
    // Sizes each in range whose product is not: 5 parts of 2000 hidden units with a history of 10
    // would make a temporal layer of 1e9 weights (4 GB); 300 units with a history of 13 are 2.9e7.
    auto big = gait_config_parse(
        nlohmann::json::parse(R"({"layer1": {"hidden": 2000}, "layer2": {"history": 10}})"),
        "c.json");
    REQUIRE(!big.ok());
    CHECK(big.error().message ==
          "c.json: config.layer1.hidden 2000 for 5 parts with config.layer2.history 10: the "
          "temporal layer would hold 1e+09 weights, "
          "more than the limit of 67108864");
    auto under = gait_config_parse(
        nlohmann::json::parse(R"({"layer1": {"hidden": 300}, "layer2": {"history": 13},
        "generation": {"seed_frames": [0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 30, 33, 36]}})"),
        "c.json");
    CHECK_MESSAGE(under.ok(), (under.ok() ? "" : under.error().message));
    // The shipped reference configuration parses and equals the built-in defaults.
    auto paper = gait_config_load(std::string(TDBN_SOURCE_DIR) + "/configs/paper.json");
    REQUIRE_MESSAGE(paper.ok(), (paper.ok() ? "" : paper.error().message));
    // The defaults leave the body parts to the rig, which gives paper.json's on CMU skeletons
    // (tests/integration/test_rig_channels.cpp).
    nlohmann::json paper_json = gait_config_to_json(paper.value());
    paper_json["features"].erase("parts");
    CHECK(paper_json == gait_config_to_json(GaitConfig{}));
}
