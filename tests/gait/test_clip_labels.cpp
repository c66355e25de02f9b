// Label patterns (gait/clip_labels.h): a clip's gait and style read from its file name, and a
// data folder's files expanded into gaits, styles, training and held-out clips.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "gait/clip_labels.h"
#include "gait/gait_config.h"

using namespace tdbn;

namespace {

// A folder of empty files with these names (the label pattern reads names only).
std::string folder_of(const std::string& name, std::initializer_list<const char*> files) {
    const auto dir = std::filesystem::temp_directory_path() / ("tdbn_labels_" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    for (const char* f : files) std::ofstream(dir / f).put('\n');
    return dir.string();
}

}  // namespace

TEST_CASE("a label pattern reads the gait and the style from a file name") {
    const GaitVocabulary none;
    auto l = clip_label("dataset-2_{gait}_{style}_*.bvh",
                        "dataset-2_walk-turn-left_exhausted_017.bvh", none, none);
    REQUIRE(l.has_value());
    CHECK(l->gait == "walk-turn-left");
    CHECK(l->style == "exhausted");
    CHECK_FALSE(
        clip_label("dataset-2_{gait}_{style}_*.bvh", "dataset-1_walk_normal_001.bvh", none, none));
    CHECK_FALSE(
        clip_label("dataset-2_{gait}_{style}_*.bvh", "dataset-2_walk_normal_001.amc", none, none));
    // The shortest name fits unless the vocabulary is listed: "walk_fast" needs its gaits named.
    auto shortest = clip_label("{gait}_{style}_*.bvh", "walk_fast_tired_1.bvh", none, none);
    REQUIRE(shortest.has_value());
    CHECK(shortest->gait == "walk");
    auto listed = clip_label("{gait}_{style}_*.bvh", "walk_fast_tired_1.bvh",
                             GaitVocabulary{{"walk", "walk_fast"}}, none);
    REQUIRE(listed.has_value());
    CHECK(listed->gait == "walk_fast");
    CHECK(listed->style == "tired");
    // Glob classes and a folder.
    auto classed = clip_label("sub/{gait}-[0-9][0-9].amc", "sub/run-07.amc", none, none);
    REQUIRE(classed.has_value());
    CHECK(classed->gait == "run");
    CHECK(classed->style.empty());
    CHECK_FALSE(clip_label("sub/{gait}-[0-9][0-9].amc", "sub/run-7a.amc", none, none));
    // Brackets that make no class are characters; a class that is no class matches nothing.
    REQUIRE(clip_label("{gait}[].amc", "run[].amc", none, none).has_value());
    CHECK(clip_label("{gait}[].amc", "run[].amc", none, none)->gait == "run");
    CHECK(clip_label("{gait}_[]a].amc", "run_].amc", none, none)->gait == "run");
    CHECK_FALSE(clip_label("{gait}_[z-a].amc", "run_b.amc", none, none));
}

TEST_CASE("labels read gaits, styles, training and held-out clips from a data folder") {
    const std::string dir = folder_of(
        "expand", {"s_walk_calm_1.bvh", "s_walk_calm_2.bvh", "s_walk_big_1.bvh", "s_run_calm_1.bvh",
                   "s_run_big_1.bvh", "s_run_big_2.bvh", "other.bvh", ".s_walk_calm_9.bvh"});
    DataConfig d;
    d.gaits.clear();
    d.seed_clip.clear();
    d.labels = "s_{gait}_{style}_*.bvh";
    d.held_out_labels = {"s_{gait}_{style}_2.bvh"};
    REQUIRE(data_labels_expand(dir, d).ok());
    REQUIRE(d.gaits.size() == 2);
    CHECK(d.gaits[0].name == "run");  // sorted: none listed
    CHECK(d.gaits[1].name == "walk");
    CHECK(d.styles == std::vector<std::string>{"big", "calm"});
    CHECK(d.gaits[0].clips == std::vector<std::string>{"s_run_big_1.bvh", "s_run_calm_1.bvh"});
    CHECK(d.gaits[0].held_out == std::vector<std::string>{"s_run_big_2.bvh"});
    CHECK(d.gaits[1].clips == std::vector<std::string>{"s_walk_big_1.bvh", "s_walk_calm_1.bvh"});
    CHECK(d.gaits[1].held_out == std::vector<std::string>{"s_walk_calm_2.bvh"});
    CHECK(clip_style(d, "s_walk_calm_2.bvh").value() == 1);
    CHECK(clip_style(d, "s_run_big_1.bvh").value() == 0);
    CHECK_FALSE(clip_style(d, "s_run_odd_1.bvh").ok());

    // Listed gaits and styles keep their order, and files of other names are left out.
    DataConfig listed;
    listed.gaits = {{"walk", {}, {}}, {"run", {}, {}}};
    listed.labels = "s_{gait}_{style}_*.bvh";
    listed.styles = {"calm"};
    REQUIRE(data_labels_expand(dir, listed).ok());
    CHECK(listed.gaits[0].clips ==
          std::vector<std::string>{"s_walk_calm_1.bvh", "s_walk_calm_2.bvh"});
    CHECK(listed.gaits[1].clips == std::vector<std::string>{"s_run_calm_1.bvh"});

    // A pattern that matches nothing, and a gait it gives no clip, are errors naming it.
    DataConfig none;
    none.gaits.clear();
    none.labels = "t_{gait}_*.bvh";
    auto st = data_labels_expand(dir, none);
    REQUIRE_FALSE(st.ok());
    CHECK(st.error().message.find("t_{gait}_*.bvh") != std::string::npos);
    CHECK(st.error().message.find("--labels") != std::string::npos);
    DataConfig broken;
    broken.gaits.clear();
    broken.labels = "s_{gait}_[z-a]*.bvh";
    auto invalid = data_labels_expand(dir, broken);
    REQUIRE_FALSE(invalid.ok());
    CHECK(invalid.error().message.find("is not a valid glob") != std::string::npos);
    DataConfig missing;
    missing.gaits = {{"walk", {}, {}}, {"hop", {}, {}}};
    missing.labels = "s_{gait}_{style}_*.bvh";
    auto hop = data_labels_expand(dir, missing);
    REQUIRE_FALSE(hop.ok());
    CHECK(hop.error().message.find("'hop'") != std::string::npos);

    // A configuration's labels are checked where they enter.
    nlohmann::json bad = {{"data", {{"labels", "s_{style}_*.bvh"}}}};
    auto parsed = gait_config_parse(bad, "bad.json");
    REQUIRE_FALSE(parsed.ok());
    CHECK(parsed.error().message.find("{gait}") != std::string::npos);
    nlohmann::json clash = {{"data",
                             {{"labels", "s_{gait}_{style}_*.bvh"},
                              {"gaits", {{{"name", "walk"}}, {{"name", "run"}}}},
                              {"styles", {"run", "calm"}}}}};
    auto clashed = gait_config_parse(clash, "clash.json");
    REQUIRE_FALSE(clashed.ok());
    CHECK(clashed.error().message.find("both a gait and a style") != std::string::npos);
    std::filesystem::remove_all(dir);
}
