// The platform's key path in a real window (GLFW under Xvfb, run by xvfb-run): key events sent
// through the X server, a press and its release both before the next frame (a tap shorter than
// a frame), go through GLFW's callback to the viewer and to Dear ImGui, switch the command, and
// the change they make is marked in the plots and in the Gait panel's timeline.
#include <doctest/doctest.h>
#include <imgui.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/run.h"
#include "render/gl_api.h"
#include "ui/panels.h"
#include "ui/ui_audit.h"
#include "viewer/x11_tap.h"

using namespace tdbn::viewer;
using tdbn::GaitCommand;

namespace {

constexpr int kWidth = 900, kHeight = 600;
constexpr int kKeyR =
    82;  // GLFW_KEY_R: Dear ImGui's GLFW backend indexes io.KeysDown by GLFW's codes

// The viewer in a window, stepped frame by frame as run_window steps it (one model step a frame).
struct WindowedViewer {
    Window window;
    ViewerApp app;
    FrameInput frame;
    double last = 0;
    std::string error;
    bool ok = false;

    explicit WindowedViewer(std::vector<std::string> models = {}) {
        ok = window.open(kWidth, kHeight, "tdbn-viewer key test", true, error) &&
             tdbn::gl::gl_load(&Window::proc_address).empty();
        if (!ok) return;
        ui_create();
        window.imgui_init();
        ui_gl_init();
        ViewerOptions o;
        o.frames = 100000;  // one model step a frame
        o.models = std::move(models);
        ok = app.init(o, error);
        last = window.time();
    }
    ~WindowedViewer() {
        if (!window.handle()) return;
        if (ok) app.shutdown();
        ui_gl_shutdown();
        window.imgui_shutdown();
        ui_destroy();
        window.close();
    }
    // One frame; the pixels are read before the swap when asked for.
    void step(std::vector<unsigned char>* pixels = nullptr) {
        REQUIRE(window_frame(window, app, frame, last));
        if (pixels) app.read_pixels(frame.width, frame.height, *pixels);
        window.swap();
    }
};

bool is_marker(const unsigned char* p) {
    return std::abs(p[0] - 200) <= 40 && std::abs(p[1] - 80) <= 40 && std::abs(p[2] - 40) <= 40;
}

// Rows of the area with a marker-coloured pixel within a pixel of column x.
int marked_rows(const std::vector<unsigned char>& rgb, int width, const Rect& area, float x) {
    int rows = 0;
    for (int y = static_cast<int>(area.y0) + 1; y < static_cast<int>(area.y1) - 1; ++y) {
        bool marked = false;
        for (int c = static_cast<int>(std::floor(x)) - 1; c <= static_cast<int>(std::floor(x)) + 1;
             ++c)
            marked |= is_marker(
                &rgb[(static_cast<std::size_t>(y) * width + static_cast<std::size_t>(c)) * 3]);
        rows += marked;
    }
    return rows;
}

}  // namespace

TEST_CASE(
    "a tap of R or W shorter than a frame switches the command, reaches ImGui, and is marked in "
    "the plots and the timeline") {
    WindowedViewer v;
    REQUIRE_MESSAGE(v.ok, v.error);
    ui_audit().enabled = true;
    for (int k = 0; k < 30; ++k) v.step();
    const tdbn::GaitVocabulary& gaits = v.app.character(0).model().gaits;
    const int walk = gaits.find("walk"), run = gaits.find("run");
    REQUIRE(walk >= 0);
    REQUIRE(run >= 0);
    CHECK(v.app.state().command_target == GaitCommand::single(walk));

    // Press and release, both queued before the next frame polls.
    REQUIRE(x11_send_tap(v.window.handle(), "r"));
    const int change_step =
        v.app.view().step;  // the step this frame takes, the first under the new target
    v.step();
    CHECK(v.app.state().command_target == GaitCommand::single(run));
    // Dear ImGui saw the key down for this frame (pressed this frame) ...
    CHECK(ImGui::GetIO().KeysDown[kKeyR]);
    CHECK(ImGui::GetIO().KeysDownDuration[kKeyR] == 0.0f);
    v.step();
    // ... and up in the next.
    CHECK_FALSE(ImGui::GetIO().KeysDown[kKeyR]);

    // The smoothed command gets there, and the change is marked where it began.
    for (int k = 0; k < 30; ++k) v.step();
    CHECK(v.app.view().command == GaitCommand::single(run));
    std::vector<unsigned char> rgb;
    v.step(&rgb);
    const UiView& view = v.app.view();
    const int expected = kPlotSteps - 1 - (view.step - 1 - change_step);
    REQUIRE(view.marker_count >= 1);
    CHECK(view.markers[static_cast<std::size_t>(view.marker_count - 1)] == expected);
    // In the image: a marker line across the timeline and across every channel plot there.
    const UiAudit& audit = ui_audit();
    int areas = 0;
    for (int a = 0; a < audit.area_count; ++a) {
        const UiAreaRecord& area = audit.areas[static_cast<std::size_t>(a)];
        const std::string name = area.name.data();
        if (name.find("RBM") != std::string::npos || name.find("temporal") != std::string::npos)
            continue;  // training curves
        if (name.rfind("label: ", 0) == 0 || name == "timeline slider") continue;  // not plots
        ++areas;
        const float x =
            area.rect.x0 + area.rect.width() * static_cast<float>(expected) / (kPlotSteps - 1);
        const int rows = static_cast<int>(area.rect.height()) - 2;
        CAPTURE(name);
        CHECK(marked_rows(rgb, kWidth, area.rect, x) >= rows * 3 / 4);
        CHECK(marked_rows(rgb, kWidth, area.rect, x - 12) <= rows / 4);  // and not everywhere
    }
    CHECK(areas == 1 + kPlotChannels);

    // W back to walk; of two taps before one frame, the last counts.
    REQUIRE(x11_send_tap(v.window.handle(), "w"));
    v.step();
    CHECK(v.app.state().command_target == GaitCommand::single(walk));
    REQUIRE(x11_send_tap(v.window.handle(), "w"));
    REQUIRE(x11_send_tap(v.window.handle(), "r"));
    v.step();
    CHECK(v.app.state().command_target == GaitCommand::single(run));
    // Space, tapped once, pauses.
    REQUIRE(x11_send_tap(v.window.handle(), "space"));
    v.step();
    CHECK(v.app.state().paused);
    ui_audit().enabled = false;
}

TEST_CASE(
    "taps of A and Left turn the target heading left, D and Right right, and the character turns "
    "towards it") {
    WindowedViewer v;
    REQUIRE_MESSAGE(v.ok, v.error);
    for (int k = 0; k < 10; ++k) v.step();
    CHECK(v.app.state().heading == 0.0f);
    REQUIRE(x11_send_tap(v.window.handle(), "a"));
    v.step();
    CHECK(v.app.state().heading == doctest::Approx(15.0));
    REQUIRE(x11_send_tap(v.window.handle(), "Left"));
    v.step();
    CHECK(v.app.state().heading == doctest::Approx(30.0));
    // The body turns at its bounded rate (at most 90 degrees a second, 2.25 a step at 40 Hz) and
    // gets there.
    const double before = v.app.character(0).heading();
    v.step();
    const double turned = v.app.character(0).heading() - before;
    CHECK(turned > 0.0);
    CHECK(turned <= 2.26);
    for (int k = 0; k < 40; ++k) v.step();
    CHECK(v.app.character(0).heading() == doctest::Approx(30.0).epsilon(0.1));
    REQUIRE(x11_send_tap(v.window.handle(), "d"));
    REQUIRE(x11_send_tap(v.window.handle(), "Right"));
    v.step();
    CHECK(v.app.state().heading == doctest::Approx(0.0).epsilon(0.01));
}

TEST_CASE("Shift and a digit choose a style and keep the gait; a gait key keeps the style") {
    WindowedViewer v({std::string(TDBN_SOURCE_DIR) + "/assets/models/bandai_styles.tdbn"});
    REQUIRE_MESSAGE(v.ok, v.error);
    for (int k = 0; k < 5; ++k) v.step();
    REQUIRE(v.app.view().styles.size() == 4);
    CHECK(v.app.state().command_target == GaitCommand::single(0, 0));
    REQUIRE(x11_send_tap(v.window.handle(), "3", true));  // Shift+3: the third style
    v.step();
    CHECK(v.app.state().command_target == GaitCommand::single(0, 2));
    REQUIRE(x11_send_tap(v.window.handle(), "2"));  // 2: the second gait, the style kept
    v.step();
    CHECK(v.app.state().command_target == GaitCommand::single(1, 2));
    REQUIRE(x11_send_tap(v.window.handle(), "1", true));
    v.step();
    CHECK(v.app.state().command_target == GaitCommand::single(1, 0));
    // A style number the model does not have changes nothing.
    REQUIRE(x11_send_tap(v.window.handle(), "9", true));
    v.step();
    CHECK(v.app.state().command_target == GaitCommand::single(1, 0));
}
