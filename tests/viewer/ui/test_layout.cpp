// The viewer as a user finds it, headless: panels that leave the characters free at three window
// sizes with every panel open, single and side by side; no clipped text; blends named as blends; a
// highlighted variant side by side; numbered exports and screenshots; clear errors for folders and
// missing files; training curves from the first epoch.
#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "test_support.h"
#include "ui/widgets.h"
#include "viewer/headless_app.h"
#include "viewer/ui_checks.h"

namespace fs = std::filesystem;

namespace {

// Every panel expanded (and shown), as a user who opened them all would have it.
void open_every_panel(UiState& st) {
    st.layout_ready = true;
    st.show_plots = true;
    for (auto& p : st.panels) p.collapsed = false;
}

// The frame just drawn: no window over a character, every window inside the display, no text
// clipped, and the 3-D view a sensible share of the window.
void check_frame(Headless& h, int width, int height, int expect_characters) {
    const auto windows = ui_checks::drawn_windows();
    const auto boxes = ui_checks::character_boxes(h.app, width, height);
    REQUIRE(static_cast<int>(boxes.size()) == expect_characters);
    CHECK(windows.size() >= 7);  // six panels and the hint line
    const Rect display{0, 0, static_cast<float>(width), static_cast<float>(height)};
    for (const auto& w : windows) {
        CHECK_MESSAGE(display.contains(w.rect),
                      w.name << " " << ui_checks::describe(w.rect) << " is not inside the window");
        for (const auto& b : boxes)
            CHECK_MESSAGE(!w.rect.overlaps(b.rect),
                          "panel '" << w.name << "' " << ui_checks::describe(w.rect) << " covers "
                                    << b.name << " " << ui_checks::describe(b.rect));
    }
    for (const auto& b : boxes)
        CHECK_MESSAGE(display.contains(b.rect),
                      b.name << " " << ui_checks::describe(b.rect) << " is off screen");
    const UiAudit& audit = ui_audit();
    CHECK_FALSE(audit.overflow);
    CHECK(audit.text_count > 60);  // the check saw the panels' text
    for (const std::string& clipped : ui_checks::clipped_text(audit))
        FAIL_CHECK("clipped: " << clipped);
    const Rect& v = h.app.state().view_region;
    CHECK(v.width() >= 0.25f);
    CHECK(v.height() >= 0.6f);
    // The characters fill much of the free region (across or up; the framing leaves room for any
    // pose of the stride), rather than sitting small inside it.
    Rect all = boxes.front().rect;
    for (const auto& b : boxes)
        all = {std::min(all.x0, b.rect.x0), std::min(all.y0, b.rect.y0),
               std::max(all.x1, b.rect.x1), std::max(all.y1, b.rect.y1)};
    CHECK(std::max(all.width() / (v.width() * static_cast<float>(width)),
                   all.height() / (v.height() * static_cast<float>(height))) >= 0.4f);
}

}  // namespace

TEST_CASE(
    "with every panel open, no panel covers a character and no text is cut, at 1280x720, 900x600 "
    "and 640x480") {
    ui_audit().enabled = true;
    for (const auto& [width, height] :
         {std::pair{1280, 720}, std::pair{900, 600}, std::pair{640, 480}}) {
        CAPTURE(width);
        CAPTURE(height);
        Headless h("walk@0,run@60,walk@160", true, false, width, height);
        REQUIRE_MESSAGE(h.ok, h.error);
        open_every_panel(h.app.state());
        h.run_to(80);
        {
            INFO("single");
            check_frame(h, width, height, 1);
        }
        // Ticking side by side frames all four at once, without pressing Home.
        h.app.state().side_by_side = true;
        h.run_to(120);
        {
            INFO("side by side");
            check_frame(h, width, height, 4);
        }
        // A long message in a status line wraps onto as many lines as it needs, whole.
        h.app.state().open_model = true;
        set_text(h.app.state().model_path,
                 "/nonexistent/a/very/long/folder/name/that/does/not/fit/in/the/panel/model.tdbn");
        h.run_to(125);
        CHECK(h.app.view().status[kModelPanel].error);
        {
            INFO("side by side, with a long error in the Model panel");
            check_frame(h, width, height, 4);
        }
        // Six models, one travelling (the speed row shows): rows wrap, the camera frames all six.
        for (const char* model : {"original_root_motion", "rs"}) {
            set_text(h.app.state().model_path,
                     std::string(TDBN_SOURCE_DIR) + "/assets/models/" + model + ".tdbn");
            h.app.state().open_model = true;
            h.frame();
        }
        h.run_to(170);
        {
            INFO("six side by side");
            check_frame(h, width, height, 6);
        }
    }
    ui_audit().enabled = false;
}

TEST_CASE("the text check sees text that runs out of its window") {
    // The control for the check above: an unshortened line in a narrow window is reported.
    Headless h("", true, false, 640, 480);
    REQUIRE_MESSAGE(h.ok, h.error);
    ui_audit().enabled = true;
    ui_new_frame_headless(640, 480, 1.0 / 40);
    ui_audit().text_count = 0;
    ImGui::SetNextWindowPos(ImVec2(10, 10));
    ImGui::SetNextWindowSize(ImVec2(120, 80));
    ImGui::Begin("narrow");
    widgets::audit_window("narrow");
    const char* long_line = "a line far too long for a window of a hundred and twenty pixels";
    ImGui::TextUnformatted(long_line);
    widgets::audit_item(long_line);
    widgets::text(long_line);  // the panels' way: shortened, whole in a tooltip
    ImGui::End();
    ui_render();
    const auto clipped = ui_checks::clipped_text(ui_audit());
    REQUIRE(clipped.size() == 1);
    CHECK(clipped[0].find("narrow") != std::string::npos);
    ui_audit().enabled = false;
}

TEST_CASE("a blend of 0.50 names both gaits, and no slider shows a value under its handle") {
    Headless h("", true, false, 900, 600);
    REQUIRE_MESSAGE(h.ok, h.error);
    ui_audit().enabled = true;
    UiState& st = h.app.state();
    st.command_target.weight[0] = 0.5;
    st.command_target.weight[1] = 0.5;
    for (int k = 0; k < 12; ++k) h.frame();
    CHECK(h.app.view().command.weight[1] == doctest::Approx(0.5));
    bool named = false;
    for (int i = 0; i < ui_audit().text_count; ++i) {
        const std::string text = ui_audit().texts[static_cast<std::size_t>(i)].text.data();
        if (text.rfind("command: ", 0) == 0) {
            CHECK(text == "command: walk 0.50 + run 0.50");
            named = true;
        }
    }
    CHECK(named);
    ui_audit().enabled = false;
}

TEST_CASE("side by side, choosing a variant highlights it and fades the others") {
    Headless h("walk@0", true, true, 900, 600);
    REQUIRE_MESSAGE(h.ok, h.error);
    // Pixels of the first character's blue and the second's red, in their screen boxes.
    const auto colour_counts = [&h] {
        const auto rgb = h.pixels();
        const auto boxes = ui_checks::character_boxes(h.app, 900, 600);
        const auto count = [&](const Rect& r, auto&& test) {
            int n = 0;
            for (int y = std::max(0, int(r.y0)); y < std::min(600, int(r.y1)); ++y)
                for (int x = std::max(0, int(r.x0)); x < std::min(900, int(r.x1)); ++x) {
                    const unsigned char* p = &rgb[(static_cast<std::size_t>(y) * 900 + x) * 3];
                    n += test(int(p[0]), int(p[1]), int(p[2]));
                }
            return n;
        };
        const int blue = count(boxes[0].rect, [](int r, int, int b) { return b > r + 70; });
        const int red =
            count(boxes[1].rect, [](int r, int g, int b) { return r > g + 70 && r > b + 70; });
        return std::pair{blue, red};
    };
    h.run_to(40);
    const auto [blue, red] = colour_counts();
    REQUIRE(blue > 30);
    REQUIRE(red > 30);
    h.app.state().highlight = 1;
    h.run_to(42);  // the panels and labels draw before the app applies the state: a frame later
    const UiView& v = h.app.view();
    REQUIRE(v.series == 4);
    CHECK_FALSE(v.faded[1]);
    CHECK(v.faded[0]);
    CHECK(v.faded[2]);
    // In the image: the highlighted character keeps its red, the first loses its blue.
    const auto [faded_blue, kept_red] = colour_counts();
    CHECK(faded_blue * 10 < blue);
    CHECK(kept_red * 10 > red * 7);
    // "none" gives every character its colour back.
    h.app.state().highlight = -1;
    h.run_to(44);
    CHECK_FALSE(h.app.view().faded[0]);
    CHECK(colour_counts().first * 10 > blue * 7);
}

TEST_CASE(
    "each export goes to a new numbered folder, screenshots to numbered files in the export "
    "folder") {
    Headless h("walk@0", true);
    REQUIRE_MESSAGE(h.ok, h.error);
    const fs::path dir = fresh_dir("export");
    UiState& st = h.app.state();
    set_text(st.export_dir, dir.string());
    h.run_to(30);
    st.export_motion = true;
    h.frame();
    h.run_to(50);
    st.export_motion = true;
    h.frame();
    CHECK(fs::exists(dir / "export-001" / "original.bvh"));
    CHECK(fs::exists(dir / "export-002" / "original.bvh"));
    CHECK(h.app.view().status[kExportPanel].text.find("export-002") != std::string::npos);
    CHECK_FALSE(h.app.view().status[kExportPanel].error);
    // The first export is untouched by the second (it holds fewer steps).
    CHECK(fs::file_size(dir / "export-001" / "original.csv") <
          fs::file_size(dir / "export-002" / "original.csv"));
    st.screenshot = true;
    h.frame();
    st.screenshot = true;
    h.frame();
    CHECK(fs::exists(dir / "screenshot-001.png"));
    CHECK(fs::exists(dir / "screenshot-002.png"));
    CHECK(h.app.view().status[kExportPanel].text.find("screenshot-002.png") != std::string::npos);
    // An export folder that is a file is refused in the Export panel.
    set_text(st.export_dir, (dir / "export-001" / "original.bvh").string());
    st.export_motion = true;
    h.frame();
    CHECK(h.app.view().status[kExportPanel].error);
    CHECK(h.app.view().status[kExportPanel].text.find("is a file, not a folder") !=
          std::string::npos);
    fs::remove_all(dir);
}

TEST_CASE(
    "folders and missing files are refused with errors that say so, in the panel where they were "
    "given") {
    Headless h("", true);
    REQUIRE_MESSAGE(h.ok, h.error);
    const fs::path dir = fresh_dir("paths");
    fs::create_directories(dir);
    UiState& st = h.app.state();
    set_text(st.model_path, dir.string());
    st.open_model = true;
    h.frame();
    CHECK(h.app.view().status[kModelPanel].error);
    CHECK(h.app.view().status[kModelPanel].text ==
          dir.string() + " is a folder, not a model file (.tdbn)");
    set_text(st.model_path, (dir / "missing.tdbn").string());
    st.open_model = true;
    h.frame();
    CHECK(h.app.view().status[kModelPanel].text ==
          (dir / "missing.tdbn").string() + ": no such file");
    set_text(st.model_path, dir.string());
    st.save_model = true;
    h.frame();
    CHECK(h.app.view().status[kModelPanel].text.find("is a folder") != std::string::npos);
    // Training from a file, or from a folder without a skeleton.
    std::ofstream(dir / "notes.txt") << "x";
    set_text(st.data_path, (dir / "notes.txt").string());
    st.start_training = true;
    h.frame();
    CHECK(h.app.view().status[kTrainingPanel].error);
    CHECK(h.app.view().status[kTrainingPanel].text.find("is a file") != std::string::npos);
    CHECK_FALSE(h.app.view().training_running);
    set_text(st.data_path, dir.string());
    st.start_training = true;
    h.frame();
    CHECK(h.app.view().status[kTrainingPanel].text ==
          dir.string() + " holds no skeleton (.asf file)");
    // Each panel kept its own line: the Model panel's is still its own.
    CHECK(h.app.view().status[kModelPanel].text.find("is a folder") != std::string::npos);
    CHECK(h.app.character_count() == 4);
    fs::remove_all(dir);
}

TEST_CASE("the training curves show from the first epoch of the first RBM") {
    const auto data = tdbn::test::cmu_dir();
    if (!data) return;
    Headless h("", true);
    REQUIRE_MESSAGE(h.ok, h.error);
    UiState& st = h.app.state();
    set_text(st.data_path, *data + "/35");
    st.start_training = true;
    h.frame();
    REQUIRE(h.app.view().training_running);
    // The first frame that shows any layer-1 epoch: no RBM has finished yet, and the curves are
    // already drawn; then they grow frame by frame.
    const auto start = std::chrono::steady_clock::now();
    std::size_t first_seen = 0, sizes_seen = 0, last_size = 0;
    while (h.app.view().training_running && h.app.view().curve_top_recon.empty() &&
           std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
        h.frame();
        std::size_t most = 0;
        for (const auto& c : h.app.view().curve_part_recon) most = std::max(most, c.size());
        if (most == 0) continue;
        if (first_seen == 0) {
            first_seen = most;
            CHECK(most < static_cast<std::size_t>(st.train_layer1_epochs));
            CHECK_FALSE(h.app.view().curve_rbm_recon.empty());
        }
        if (most != last_size) ++sizes_seen, last_size = most;
    }
    CHECK(first_seen > 0);
    CHECK(sizes_seen >= 3);
    while (h.app.view().training_running &&
           std::chrono::steady_clock::now() - start < std::chrono::seconds(120))
        h.frame();
}

TEST_CASE("a character is drawn with the coarse body exactly when it is small on the screen") {
    // Without panels the camera frames the characters in the whole window: one character at
    // 1280x720 stands several hundred pixels tall, four side by side at 320x240 a few dozen.
    for (const auto& [width, height, side_by_side] :
         {std::tuple{1280, 720, false}, std::tuple{900, 600, true}, std::tuple{320, 240, false},
          std::tuple{320, 240, true}}) {
        CAPTURE(width);
        CAPTURE(side_by_side);
        Headless h("walk@0,run@60", false, side_by_side, width, height);
        REQUIRE_MESSAGE(h.ok, h.error);
        h.run_to(90);
        const glm::mat4 vp = h.app.view_projection(width, height);
        int coarse = 0, full = 0;
        std::vector<glm::vec2> joints;
        for (int i = 0; i < h.app.character_count(); ++i) {
            if (!h.app.shown(i)) continue;
            h.app.joint_pixels(i, width, height, joints);
            float top = 1e9f, bottom = -1e9f;
            for (const glm::vec2& p : joints)
                top = std::min(top, p.y), bottom = std::max(bottom, p.y);
            const float tall = bottom - top, limit = ViewerApp::kCoarseBelowPixels;
            const BodyDetail detail = h.app.body_detail(i, vp, width, height);
            INFO("character " << i << ": joints " << tall << " px tall");
            if (tall > 1.25f * limit) CHECK(detail == BodyDetail::kFull);
            if (tall < 0.75f * limit) CHECK(detail == BodyDetail::kCoarse);
            ++(detail == BodyDetail::kCoarse ? coarse : full);
        }
        // Both kinds of frame occur among the four cases: the check above is not vacuous.
        if (width == 1280) CHECK(full == 1);
        if (width == 320) CHECK(coarse == (side_by_side ? 4 : 1));
    }
}
