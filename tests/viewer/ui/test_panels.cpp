// The viewer's panels driven through their UI state, headless: the gait recogniser's label,
// background training, opening models, exporting motion and recording frames.
#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "support/exported_motion.h"
#include "synthesis/gait_generator.h"
#include "synthesis/locomotion.h"
#include "test_support.h"
#include "viewer/headless_app.h"

namespace fs = std::filesystem;

TEST_CASE(
    "the Gait panel's recognised gait follows walk, run, walk on the bundled original model") {
    Headless h("walk@0,run@100,walk@200", true);
    REQUIRE_MESSAGE(h.ok, h.error);
    const auto recognised = [&h] {
        return std::string(h.app.view().recognised[0] ? h.app.view().recognised[0] : "-");
    };
    h.run_to(90);
    CHECK(recognised() == "walk");
    h.run_to(190);
    CHECK(recognised() == "run");
    h.run_to(290);
    CHECK(recognised() == "walk");
}

TEST_CASE(
    "the Training panel trains in the background while frames keep coming, then plays the new "
    "model") {
    const auto data = tdbn::test::cmu_dir();
    if (!data) return;  // cmu_dir() has failed the test, or noted the skip
    Headless h("", true);
    REQUIRE_MESSAGE(h.ok, h.error);
    const int before = h.app.character_count();
    UiState& st = h.app.state();
    set_text(st.data_path, *data + "/35");
    st.train_layer1_epochs = 200;  // the reference schedule: a shorter one learns no gait
    st.train_layer2_epochs = 40;
    st.train_seed = 3;
    st.start_training = true;
    int frames_while_training = 0;
    const auto start = std::chrono::steady_clock::now();
    h.frame();
    // The user edits the fields while it trains: the new model keeps the name it was started with.
    st.train_seed = 9;
    st.train_variant = 2;
    while (h.app.view().training_running &&
           std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
        h.frame();
        ++frames_while_training;
    }
    INFO(h.app.view().status[kTrainingPanel].text);
    REQUIRE_FALSE(h.app.view().training_running);
    CHECK(frames_while_training > 5);  // the loop kept drawing
    CHECK(h.app.view().curve_rbm_recon.size() == 200);
    CHECK(h.app.view().curve_top_recon.size() == 40);
    CHECK(h.app.view().curve_rbm_recon.back() < h.app.view().curve_rbm_recon.front());
    CHECK(h.app.view().training_fraction == doctest::Approx(1.0));
    REQUIRE(h.app.character_count() == before + 1);
    CHECK(h.app.state().variant == before);
    CHECK(h.app.character(before).label() == "trained original s3");
    // The new model plays: its legs move.
    const int ch =
        h.app.character(before).model().skeleton.find_channel("lfemur", tdbn::Channel::kRx);
    double lo = 1e9, hi = -1e9;
    for (int k = 0; k < 60; ++k) {
        h.frame();
        const double v = h.app.character(before).frame()[static_cast<std::size_t>(ch)];
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    CHECK(hi - lo > 5.0);
}

TEST_CASE("a bad training folder is reported in the panel, and the viewer goes on") {
    Headless h("", true);
    REQUIRE_MESSAGE(h.ok, h.error);
    set_text(h.app.state().data_path, "/nonexistent/data");
    h.app.state().start_training = true;
    for (int k = 0; k < 400 && (k == 0 || h.app.view().training_running); ++k) h.frame();
    CHECK(h.app.view().status[kTrainingPanel].text.find("/nonexistent/data") != std::string::npos);
    CHECK(h.app.view().status[kTrainingPanel].error);
    CHECK(h.app.character_count() == 4);
}

TEST_CASE("opening a model adds a character; a bad file is reported, not fatal") {
    Headless h("", true);
    REQUIRE_MESSAGE(h.ok, h.error);
    set_text(h.app.state().model_path, std::string(TDBN_SOURCE_DIR) + "/assets/models/rs.tdbn");
    h.app.state().open_model = true;
    h.frame();
    REQUIRE(h.app.character_count() == 5);
    CHECK(h.app.character(4).label() == "rs");
    CHECK(h.app.state().variant == 4);
    set_text(h.app.state().model_path, "/nonexistent/model.tdbn");
    h.app.state().open_model = true;
    h.frame();
    CHECK(h.app.character_count() == 5);
    CHECK(h.app.view().status[kModelPanel].text.find("/nonexistent/model.tdbn") !=
          std::string::npos);
    CHECK(h.app.view().status[kModelPanel].error);
    // Saving the shown model writes a file that opens again.
    const fs::path dir = fresh_dir("save");
    fs::create_directories(dir);
    set_text(h.app.state().model_path, (dir / "copy.tdbn").string());
    h.app.state().save_model = true;
    h.frame();
    CHECK(tdbn::gait_model_load((dir / "copy.tdbn").string()));
    fs::remove_all(dir);
}

TEST_CASE(
    "Export writes the recorded steps as BVH, AMC and CSV that read back, and PNG frames while "
    "recording") {
    Headless h("walk@0,run@60", true);
    REQUIRE_MESSAGE(h.ok, h.error);
    const fs::path dir = fresh_dir("export");
    UiState& st = h.app.state();
    set_text(st.export_dir, dir.string());
    st.export_amc = true;
    h.run_to(120);
    st.export_motion = true;
    h.frame();  // exports the 120 steps recorded before this frame
    // The files hold the 120 steps the model generates under the script (steps 0-59 walk, 60-119
    // run), generated afresh here rather than taken from the viewer's history.
    const tdbn::GaitModel& model = h.app.character(0).model();
    std::vector<tdbn::GaitCommand> commands(120, tdbn::GaitCommand::single(0));
    for (int s = 60; s < 120; ++s)
        commands[static_cast<std::size_t>(s)] = tdbn::GaitCommand::single(1);
    // As drawn: placed on the ground by the character's locomotion (its default travel, feet
    // planted).
    tdbn::LocomotionOptions walking;
    walking.travel = tdbn::travel_mode_default(model);
    auto placed = tdbn::locomote(model, tdbn::generate_motion(model, commands), {}, walking);
    REQUIRE(placed.ok());
    const tdbn::Motion& generated = placed.value();
    CHECK(tdbn::test::bvh_file_check((dir / "export-001/original.bvh").string(), model.skeleton,
                                     generated, 0.01) == "");
    CHECK(tdbn::test::amc_file_check((dir / "export-001/original.amc").string(), model.skeleton,
                                     generated) == "");
    CHECK(tdbn::test::csv_file_check((dir / "export-001/original.csv").string(), model.skeleton,
                                     generated, model.gaits, commands) == "");
    // PNG frames: one per displayed frame while the box is ticked.
    st.record_frames = true;
    for (int k = 0; k < 12; ++k) h.frame();
    st.record_frames = false;
    h.frame();
    int pngs = 0;
    for (const auto& e : fs::directory_iterator(dir / "frames-001"))
        pngs += e.path().extension() == ".png";
    CHECK(pngs == 12);
    CHECK(h.app.view().status[kExportPanel].text.find("12 frames") != std::string::npos);
    fs::remove_all(dir);
}

TEST_CASE("a click on the floor walks the character there; the keys take over again") {
    Headless h("", false, false, 640, 480);
    REQUIRE_MESSAGE(h.ok, h.error);
    h.run_to(40);
    // A point on the floor 3 m to the character's left and 1 m ahead, where the camera shows it.
    const tdbn::viewer::Character& c = h.app.character(h.app.state().variant);
    const tdbn::Vec3 root = c.positions()[0];
    const glm::vec3 goal(static_cast<float>(root.x()) + 3.0f, 0.0f,
                         static_cast<float>(root.z()) + 1.0f);
    glm::vec2 pixel;
    REQUIRE(project_to_pixels(h.app.view_projection(640, 480), goal, 640, 480, pixel));
    h.frame_with_mouse(pixel.x, pixel.y, true);
    h.frame_with_mouse(pixel.x, pixel.y, false);
    CHECK(h.app.state().heading > 30.0f);  // it turns left towards the point
    double nearest = 1e9;
    for (int k = 0; k < 400; ++k) {
        h.frame();
        const tdbn::Vec3 p = c.positions()[0];
        nearest = std::min(nearest, std::hypot(p.x() - goal.x, p.z() - goal.z));
    }
    MESSAGE("nearest approach to the clicked point: " << nearest << " m");
    CHECK(nearest < 0.7);
}

TEST_CASE("the style model: a style blend on the timeline, and A/D's heading turned by the model") {
    ViewerOptions o = Headless::options("", true);
    o.models = {std::string(TDBN_SOURCE_DIR) + "/assets/models/bandai_styles.tdbn"};
    Headless h(o, true, 640, 480);
    REQUIRE_MESSAGE(h.ok, h.error);
    h.run_to(60);
    const UiView& v = h.app.view();
    REQUIRE(v.styles.size() == 4);
    CHECK(v.learned_turn);
    // The blend the style sliders make: normal 0.5, exhausted 0.5.
    UiState& st = h.app.state();
    st.command_target.style = {};
    st.command_target.style[0] = 0.5;
    st.command_target.style[2] = 0.5;
    h.run_to(140);
    const auto& latest = v.style_commands[kPlotSteps - 1];
    CHECK(latest[0] == doctest::Approx(0.5));
    CHECK(latest[1] == doctest::Approx(0.0));
    CHECK(latest[2] == doctest::Approx(0.5));
    CHECK(v.style_commands[kPlotSteps - 100][0] == doctest::Approx(1.0));  // before: normal
    // A heading of 90 degrees: the model is asked to turn (the locomotion does not turn it) and
    // faces it within 15 degrees three seconds later.
    st.heading = 90;
    h.frame();
    h.frame();
    CHECK(v.turn_asked > 30);
    h.run_to(140 + 90);
    CHECK(std::fabs(v.heading - 90) < 15);
    CHECK(h.app.character(0).command_history(h.app.character(0).step_count() - 1).turn_rate ==
          doctest::Approx(v.turn_asked));
}

TEST_CASE("the Training panel trains BVH clips by a configuration's labels and styles") {
    const std::string bandai = std::string(TDBN_BANDAI_DIR_DEFAULT) + "/dataset-2";
    if (!fs::exists(bandai + "/dataset-2_walk_normal_001.bvh")) {
        REQUIRE_MESSAGE(!tdbn::test::data_required(), "Bandai data not found in " << bandai);
        MESSAGE("Bandai data not found; skipped");
        return;
    }
    const fs::path dir = fresh_dir("bvh_config");
    fs::create_directories(dir);
    const std::string config = (dir / "two_styles.json").string();
    std::ofstream(config) << R"({"data": {"labels": "dataset-2_{gait}_{style}_00[12].bvh",
        "skeleton": "dataset-2_walk_normal_001.bvh", "fps": 30,
        "gaits": [{"name": "walk"}, {"name": "run"}], "styles": ["normal", "exhausted"]},
        "layer2": {"frame_step": 1}})";
    Headless h("", true);
    REQUIRE_MESSAGE(h.ok, h.error);
    UiState& st = h.app.state();
    // A configuration that is not there is named before anything runs.
    set_text(st.data_path, bandai);
    set_text(st.config_path, (dir / "missing.json").string());
    st.start_training = true;
    h.frame();
    CHECK(h.app.view().status[kTrainingPanel].text.find("missing.json: no such configuration") !=
          std::string::npos);
    set_text(st.config_path, config);
    st.train_layer1_epochs = 2;
    st.train_layer2_epochs = 2;
    st.start_training = true;
    const int before = h.app.character_count();
    const auto start = std::chrono::steady_clock::now();
    h.frame();
    while (h.app.view().training_running &&
           std::chrono::steady_clock::now() - start < std::chrono::seconds(120))
        h.frame();
    INFO(h.app.view().status[kTrainingPanel].text);
    REQUIRE(h.app.character_count() == before + 1);
    const tdbn::GaitModel& m = h.app.character(before).model();
    CHECK(m.styles.names == std::vector<std::string>{"normal", "exhausted"});
    CHECK(m.gaits.names == std::vector<std::string>{"walk", "run"});
    CHECK(m.config.model.layer1.epochs == 2);
    fs::remove_all(dir);
}
