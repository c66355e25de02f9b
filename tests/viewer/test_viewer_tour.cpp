// The viewer as a person uses it, in a real window under Xvfb (xvfb-run), driven by xdotool
// (the X server's pointer and keyboard, as a user's): drags on labels and title bars, the
// timeline, turns, taps, a click on the floor, side by side, messages, fields and small or tall
// windows. Each step checks its outcome from the viewer's own state and what the panels drew
// (ui/ui_audit.h). TDBN_TOUR_SHOTS=DIR also writes a screenshot after each step there.
#include <doctest/doctest.h>
#include <imgui.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/run.h"
#include "render/gl_api.h"
#include "test_support.h"
#include "ui/panels.h"
#include "ui/ui_audit.h"
#include "viewer/ui_checks.h"

extern "C" unsigned long glfwGetX11Window(GLFWwindow* window);  // glfw3native.h's, an X Window

using namespace tdbn::viewer;
namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 1280, kHeight = 720;

// The viewer in a window, a frame at a time as run_window draws it (one model step a frame),
// and xdotool commands run beside it while it keeps drawing.
struct Tour {
    Window window;
    ViewerApp app;
    FrameInput frame;
    double last = 0;
    std::string error, xid, folder;
    bool ok = false;
    int commands = 0;

    Tour() {
        folder = (fs::temp_directory_path() / ("tdbn-tour-" + std::to_string(::getpid()))).string();
        fs::create_directories(folder);
        ok = window.open(kWidth, kHeight, "tdbn-viewer tour", true, error) &&
             tdbn::gl::gl_load(&Window::proc_address).empty();
        if (!ok) return;
        xid = std::to_string(glfwGetX11Window(window.handle()));
        ui_create();
        window.imgui_init();
        ui_gl_init();
        ViewerOptions o;
        o.frames = 100000;  // one model step a frame
        o.data = tdbn::test::cmu_dir_configured() + "/35";
        o.export_dir = folder + "/export";
        ok = app.init(o, error);
        last = window.time();
    }
    ~Tour() {
        if (window.handle()) {
            if (ok) app.shutdown();
            ui_gl_shutdown();
            window.imgui_shutdown();
            ui_destroy();
            window.close();
        }
        std::error_code ec;
        fs::remove_all(folder, ec);
    }
    void step() {
        REQUIRE(window_frame(window, app, frame, last));
        window.swap();
    }
    void frames(int n) {
        for (int k = 0; k < n; ++k) step();
    }
    // Draws frames for at least `seconds` of wall time (the viewer's clock): what settles with a
    // time constant settles by then however fast the frames come.
    void seconds(double seconds) {
        const auto start = std::chrono::steady_clock::now();
        do step();
        while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
               seconds);
    }
    // Runs `xdotool ARGS` (with $W for the window) in the background and draws until it is done.
    void xdo(std::string args) {
        for (std::size_t at; (at = args.find("$W")) != std::string::npos;) args.replace(at, 2, xid);
        const std::string done = folder + "/xdo-" + std::to_string(commands++);
        const std::string line = "(xdotool " + args + " >/dev/null 2>&1; touch " + done + ") &";
        REQUIRE(std::system(line.c_str()) == 0);
        const auto start = std::chrono::steady_clock::now();
        while (!fs::exists(done)) {
            step();
            REQUIRE(std::chrono::steady_clock::now() - start < std::chrono::seconds(10));
        }
        frames(3);  // the last events reach ImGui and the app
    }
    void move(float x, float y) {
        xdo("mousemove --window $W " + std::to_string(int(x)) + " " + std::to_string(int(y)));
    }
    void click(float x, float y, int button = 1) {
        xdo("mousemove --window $W " + std::to_string(int(x)) + " " + std::to_string(int(y)) +
            " sleep 0.1 click " + std::to_string(button));
    }
    // A left drag from (x0, y0) to (x1, y1) in a few moves, as a hand makes it; each event a few
    // frames apart (so that a slow frame does not take a press and its release together).
    void drag(float x0, float y0, float x1, float y1) {
        std::string args = "mousemove --window $W " + std::to_string(int(x0)) + " " +
                           std::to_string(int(y0)) + " sleep 0.15 mousedown 1 sleep 0.15";
        for (int k = 1; k <= 4; ++k)
            args += " mousemove --window $W " + std::to_string(int(x0 + (x1 - x0) * k / 4)) + " " +
                    std::to_string(int(y0 + (y1 - y0) * k / 4)) + " sleep 0.1";
        xdo(args + " sleep 0.1 mouseup 1");
    }
    // Selects a text field's contents and types `text` (then Tab leaves it).
    void type_into(const Rect& field, const std::string& text) {
        click(field.x0 + 20, 0.5f * (field.y0 + field.y1));
        xdo("key ctrl+a");
        xdo("type --delay 15 '" + text + "'");
        xdo("key Tab");
    }
    void shot(const char* name) {
        const char* dir = std::getenv("TDBN_TOUR_SHOTS");
        if (!dir || !*dir) return;
        REQUIRE(window_frame(window, app, frame, last));
        fs::create_directories(dir);
        std::string e;
        CHECK_MESSAGE(app.save_screenshot(std::string(dir) + "/" + name + ".png", frame.width,
                                          frame.height, e),
                      e);
        window.swap();
    }
};

// The audit's record (a copy: the audit is redrawn every frame) of the first text in `window`
// (any window: nullptr) starting with `prefix`.
std::optional<UiTextRecord> find_text(const char* window, const std::string& prefix) {
    const UiAudit& a = ui_audit();
    for (int i = 0; i < a.text_count; ++i) {
        const UiTextRecord& t = a.texts[static_cast<std::size_t>(i)];
        if ((!window || std::string(t.window.data()) == window) &&
            std::string(t.text.data()).rfind(prefix, 0) == 0)
            return t;
    }
    return std::nullopt;
}

std::optional<UiAreaRecord> find_area(const std::string& prefix) {
    const UiAudit& a = ui_audit();
    for (int i = 0; i < a.area_count; ++i)
        if (std::string(a.areas[static_cast<std::size_t>(i)].name.data()).rfind(prefix, 0) == 0)
            return a.areas[static_cast<std::size_t>(i)];
    return std::nullopt;
}

Rect window_rect(const char* name) {
    for (const auto& w : ui_checks::drawn_windows())
        if (w.name == name) return w.rect;
    FAIL("no window " << name);
    return {};
}

// Controls (buttons, checkboxes, fields, labels) a window other than their own covers, or that
// are drawn outside where they show whole.
std::vector<std::string> hidden_controls() {
    std::vector<std::string> out = ui_checks::clipped_text(ui_audit());
    const auto windows = ui_checks::drawn_windows();
    const UiAudit& a = ui_audit();
    for (int i = 0; i < a.text_count; ++i) {
        const UiTextRecord& t = a.texts[static_cast<std::size_t>(i)];
        // Of a scrolling window, only what shows in it (the rest is scrolled out of view).
        const Rect shown{std::max(t.rect.x0, t.visible.x0), std::max(t.rect.y0, t.visible.y0),
                         std::min(t.rect.x1, t.visible.x1), std::min(t.rect.y1, t.visible.y1)};
        if (shown.width() <= 0 || shown.height() <= 0) continue;
        for (const auto& w : windows)
            if (w.name != t.window.data() && w.name.rfind("##", 0) != 0 &&
                std::string(t.window.data()).rfind("##", 0) != 0 && w.rect.overlaps(shown) &&
                std::string(t.text.data()).find("(title)") == std::string::npos)
                out.push_back(std::string(t.window.data()) + ": '" + t.text.data() + "' under " +
                              w.name);
    }
    return out;
}

// The facing of character i (degrees) averaged over `n` frames (a gait cycle's sway evens out).
double mean_facing(Tour& t, int i, int n) {
    double sum = 0;
    for (int k = 0; k < n; ++k) {
        t.step();
        sum += t.app.character(i).heading();
    }
    return sum / n;
}

// Holds A until character 0 has turned `degrees` further (or 10 s pass).
void turn_left(Tour& t, double degrees) {
    const double from = t.app.character(0).heading();
    REQUIRE(std::system(("xdotool keydown a >/dev/null 2>&1")) == 0);
    const auto start = std::chrono::steady_clock::now();
    while (t.app.character(0).heading() - from < degrees &&
           std::chrono::steady_clock::now() - start < std::chrono::seconds(10))
        t.step();
    t.xdo("keyup a");
    CHECK(t.app.character(0).heading() - from >= degrees);
}

// The largest change between consecutive plotted steps of channel c of series 0, and its span.
void plot_steps(const UiView& v, int c, float& largest_jump, float& span) {
    const auto& values = v.values[0][static_cast<std::size_t>(c)];
    float lo = 1e9f, hi = -1e9f;
    largest_jump = 0;
    for (int k = kPlotSteps - v.valid_steps; k < kPlotSteps; ++k) {
        lo = std::min(lo, values[k]), hi = std::max(hi, values[k]);
        if (k > kPlotSteps - v.valid_steps)
            largest_jump = std::max(largest_jump, std::abs(values[k] - values[k - 1]));
    }
    span = hi - lo;
}

}  // namespace

TEST_CASE("a tour of the viewer in a real window, as a person uses it") {
    if (std::system("command -v xdotool >/dev/null 2>&1") != 0) {
        FAIL("xdotool is missing (apt-get install xdotool)");
        return;
    }
    Tour t;
    REQUIRE_MESSAGE(t.ok, t.error);
    ui_audit().enabled = true;
    UiState& st = t.app.state();
    const UiView& v = t.app.view();
    t.move(640, 400);
    t.frames(40);

    {
        INFO("1. a drag on a label moves nothing; a panel moved by its title bar covers none");
        const Rect gait = window_rect("Gait");
        const auto speed = find_text("Gait", "speed 1.0x");
        REQUIRE(speed);
        const float y = 0.5f * (speed->rect.y0 + speed->rect.y1);
        t.drag(speed->rect.x1 - 12, y, speed->rect.x1 + 300, y + 150);
        t.shot("1_label_dragged");
        CHECK_FALSE(st.panels[kGaitPanel].floating);
        CHECK(window_rect("Gait").x0 == doctest::Approx(gait.x0));
        CHECK(window_rect("Gait").y0 == doctest::Approx(gait.y0));
        for (const std::string& s : hidden_controls()) FAIL_CHECK(s);
        // By its title bar it floats, beside the docked panels, covering none of them.
        t.drag(gait.x0 + 80, gait.y0 + 8, 620, 120);
        t.shot("1_title_dragged");
        CHECK(st.panels[kGaitPanel].floating);
        CHECK(window_rect("Gait").x0 > gait.x1);
        for (const std::string& s : hidden_controls()) FAIL_CHECK(s);
        // L puts it back; so does the title bar's menu.
        t.xdo("key l");
        CHECK_FALSE(st.panels[kGaitPanel].floating);
        t.drag(gait.x0 + 80, gait.y0 + 8, 620, 120);
        REQUIRE(st.panels[kGaitPanel].floating);
        const Rect model = window_rect("Model");
        t.click(model.x0 + 80, model.y0 + 8, 3);
        const auto item = find_text(nullptr, "menu: reset layout");
        REQUIRE(item);
        t.click(0.5f * (item->rect.x0 + item->rect.x1), 0.5f * (item->rect.y0 + item->rect.y1));
        CHECK_FALSE(st.panels[kGaitPanel].floating);
        CHECK(window_rect("Gait").x0 == doctest::Approx(gait.x0));
    }
    {
        INFO("2. the timeline spans the recorded steps, old at the left, live at the right");
        t.frames(60);
        const auto slider = find_area("timeline slider");
        REQUIRE(slider);
        const Rect r = slider->rect;
        const float y = 0.5f * (r.y0 + r.y1);
        t.drag(r.x1 - 4, y, r.x0 - 60, y);  // to the left end and beyond
        t.shot("2_timeline_oldest");
        CHECK(v.recorded_steps == v.step);
        CHECK(st.scrub == v.recorded_steps - 1);  // the oldest recorded step, no further
        CHECK(st.paused);
        CHECK(v.valid_steps == 1);          // the plots hold the one step up to the oldest
        t.drag(r.x0 + 4, y, r.x1 + 60, y);  // to the right end: live
        CHECK(st.scrub == 0);
        t.drag(r.x1 - 4, y, 0.5f * (r.x0 + r.x1), y);  // half way back
        CHECK(st.scrub > 10);
        const int steps = v.step;
        t.xdo("key space");  // play: back to live, and on
        CHECK(st.scrub == 0);
        CHECK_FALSE(st.paused);
        t.frames(5);
        CHECK(v.step > steps);
    }
    {
        INFO("3. a turn past 90 degrees leaves the root plots continuous");
        turn_left(t, 100);
        t.frames(60);
        t.shot("3_after_turn");
        for (int c = 0; c < 3; ++c) {
            float jump = 0, span = 0;
            plot_steps(v, c, jump, span);
            CAPTURE(v.channel_names[static_cast<std::size_t>(c)]);
            CHECK(jump < 20.0f);  // no wrap at +-180: a line, not a square wave
        }
        float jump = 0, span = 0;
        plot_steps(v, 1, jump, span);
        CHECK(span > 80.0f);  // RY shows the turn
    }
    {
        INFO("6. a 120 ms tap of A turns 15 degrees");
        t.frames(30);
        const double before = mean_facing(t, 0, 40);
        t.xdo("keydown a sleep 0.12 keyup a");
        t.frames(80);
        const double after = mean_facing(t, 0, 40);
        CHECK(after - before == doctest::Approx(15.0).epsilon(2.0 / 15.0));
        MESSAGE("a 120 ms tap turned " << after - before << " degrees");
    }
    {
        INFO("7. a click on the floor walks the character there, the goal marked");
        // Paused for the click, so the camera that follows the character holds still between
        // the pixel chosen here and xdotool's click, however long xdotool takes.
        t.xdo("key space");
        REQUIRE(st.paused);
        t.seconds(1.0);
        glm::vec3 root = t.app.drawn_root(0);
        // A pixel of the floor beside the character's feet, in the 3-D view (not under a
        // panel), and the floor's point under it.
        const glm::mat4 vp = t.app.view_projection(t.frame.width, t.frame.height);
        const float w = float(t.frame.width), h = float(t.frame.height);
        glm::vec2 feet;
        REQUIRE(project_to_pixels(vp, glm::vec3(root.x, 0.0f, root.z), t.frame.width,
                                  t.frame.height, feet));
        const Rect& r = st.view_region;
        // About 2 m away: far enough that the walk there outlasts the click's own frames (it
        // ends 0.6 m short of the goal).
        const glm::vec2 px(
            std::clamp(feet.x + (feet.x < 0.5f * (r.x0 + r.x1) * w ? 280.0f : -280.0f),
                       r.x0 * w + 40.0f, r.x1 * w - 40.0f),
            std::min(feet.y + 60.0f, r.y1 * h - 40.0f));
        const glm::mat4 inverse = glm::inverse(vp);
        const auto unproject = [&](float z) {
            const glm::vec4 p = inverse * glm::vec4(2 * px.x / w - 1, 1 - 2 * px.y / h, z, 1);
            return glm::vec3(p) / p.w;
        };
        const glm::vec3 a = unproject(-1), b = unproject(1);
        const glm::vec3 goal = a + (0.0f - a.y) / (b.y - a.y) * (b - a);
        MESSAGE("the click: pixel " << px.x << ", " << px.y << ", floor " << goal.x << ", "
                                    << goal.z << ", " << glm::distance(goal, root) << " m away");
        t.click(px.x, px.y);
        INFO("clicked at " << px.x << ", " << px.y << " in the view "
                           << ui_checks::describe(st.view_region));
        REQUIRE(t.app.goal().has_value());
        const glm::vec2 target = *t.app.goal();
        CHECK(std::hypot(target.x - goal.x, target.y - goal.z) < 0.3);
        CHECK(v.goal_points > 0);
        CHECK(find_area("goal marker").has_value());
        t.shot("7_goal");
        t.xdo("key space");  // and on
        REQUIRE_FALSE(st.paused);
        for (int k = 0; k < 600 && t.app.goal(); ++k) t.step();
        root = t.app.drawn_root(0);
        CHECK_FALSE(t.app.goal().has_value());
        CHECK(std::hypot(root.x - target.x, root.z - target.y) < 0.7);
    }
    {
        INFO("5. side by side, after running and a turn, the four stand abreast");
        const auto box = find_text("Model", "side by side");
        REQUIRE(box);
        t.click(box->rect.x0 + 8, 0.5f * (box->rect.y0 + box->rect.y1));
        REQUIRE(st.side_by_side);
        t.move(640, 400);
        t.xdo("key r");
        t.frames(60);
        turn_left(t, 90);
        // The lanes follow the group's turn and ease in what is left with a time constant of
        // 0.4 s (app/lanes.h): 2.5 s after the turn keys the lag of the turn itself is gone.
        t.frames(60);
        t.seconds(2.5);
        const int n = t.app.character_count();
        REQUIRE(n == 4);
        // Where each stands in the group's frame (along its heading, across it), the mean over
        // 60 frames: each body keeps its own stride's sway (a running pelvis moves 0.2-0.3 m each
        // way along the heading), the lanes place the strides' centres.
        std::vector<double> along(static_cast<std::size_t>(n), 0.0), across(along);
        constexpr int kFrames = 60;
        for (int f = 0; f < kFrames; ++f) {
            t.step();
            glm::vec2 centre(0.0f), facing(0.0f);
            for (int i = 0; i < n; ++i) {
                const glm::vec3 r = t.app.drawn_root(i);
                centre += glm::vec2(r.x, r.z) / float(n);
                const double a =
                    (t.app.character(i).start_facing() + t.app.character(i).heading()) *
                    std::numbers::pi / 180.0;
                facing += glm::vec2(float(std::sin(a)), float(std::cos(a)));
            }
            facing = glm::normalize(facing);
            const glm::vec2 lanes(facing.y, -facing.x);  // the lanes' axis (+x at facing 0)
            for (int i = 0; i < n; ++i) {
                const glm::vec3 r = t.app.drawn_root(i);
                const glm::vec2 d = glm::vec2(r.x, r.z) - centre;
                along[static_cast<std::size_t>(i)] += glm::dot(d, facing) / kFrames;
                across[static_cast<std::size_t>(i)] += glm::dot(d, lanes) / kFrames;
            }
        }
        const auto [lo, hi] = std::minmax_element(along.begin(), along.end());
        MESSAGE("side by side: along the heading " << *lo << " .. " << *hi << " m");
        CHECK(*hi - *lo < 0.75);  // abreast: within half a lane along the group's heading
        for (std::size_t i = 1; i < across.size(); ++i)
            CHECK(across[i] - across[i - 1] > 1.2);  // lanes apart
        t.shot("5_side_by_side");
        for (int k = 0; k < 8; ++k) t.xdo("click 5");  // pulled back
        t.shot("5_pulled_back");
        t.xdo("key Home key w");
    }
    {
        INFO("4. a long error shows whole at the top of its panel");
        const Rect training = window_rect("Training");
        if (st.panels[kTrainingPanel].collapsed) t.click(training.x0 + 10, training.y0 + 9);
        REQUIRE_FALSE(st.panels[kTrainingPanel].collapsed);
        const auto data = find_text("Training", "data");
        REQUIRE(data);
        const std::string path =
            "/nonexistent/a/very/long/folder/name/that/cannot/fit/on/one/line/of/the/panel";
        t.type_into(data->rect, path);
        const auto start = find_text("Training", "start training");
        REQUIRE(start);
        t.click(0.5f * (start->rect.x0 + start->rect.x1), 0.5f * (start->rect.y0 + start->rect.y1));
        const StatusLine& status = v.status[kTrainingPanel];
        CHECK(status.error);
        CHECK(status.text == path + ": no such folder");
        t.shot("4_long_error");
        const auto shown = find_text("Training", path.substr(0, 40));
        REQUIRE(shown);
        CHECK(shown->rect.height() > 1.5f * ImGui::GetTextLineHeight());  // wrapped
        CHECK(shown->visible.contains(shown->rect));
        CHECK(shown->rect.y1 <= find_text("Training", "data")->rect.y0);  // above the fields
    }
    {
        INFO("8. fields clamp and show it; Ctrl+A turns nothing; Ctrl+click types a value");
        const auto epochs = find_text("Training", "L1 epochs");
        REQUIRE(epochs);
        t.type_into(epochs->rect, "7");
        CHECK(st.train_layer1_epochs == 7);
        t.type_into(epochs->rect, "0");
        CHECK(st.train_layer1_epochs == 1);
        const auto seed = find_text("Training", "seed");
        REQUIRE(seed);
        t.type_into(seed->rect, "99999999999");
        CHECK(st.train_seed == 99999999999ull);
        t.type_into(seed->rect, "123456789012345678901234");
        CHECK(st.train_seed == UINT64_MAX);
        CHECK(std::string(st.seed_text.data()) == "18446744073709551615");
        const Rect stats = window_rect("Stats");
        t.click(stats.x0 + 40, stats.y1 - 6);  // leaves the fields
        const float heading = st.heading;
        t.xdo("key ctrl+a");
        t.frames(10);
        CHECK(st.heading == heading);
        const auto speed = find_text("Gait", "speed 1.0x");
        REQUIRE(speed);
        const float y = 0.5f * (speed->rect.y0 + speed->rect.y1);
        t.xdo("mousemove --window $W " + std::to_string(int(speed->rect.x0 + 30)) + " " +
              std::to_string(int(y)) +
              " keydown ctrl sleep 0.3 mousedown 1 sleep 0.2 mouseup 1 sleep 0.2 keyup ctrl");
        CHECK(ImGui::GetIO().WantTextInput);
        t.xdo("type 2");
        t.xdo("key Return");
        CHECK(st.speed == 2.0f);
    }
    {
        INFO("9. small and tall windows: whole or short labels, the view keeps most of the window");
        t.move(400, 300);
        t.xdo("windowsize $W 640 480");
        t.frames(30);
        t.shot("9_640x480");
        int labels = 0;
        for (int i = 0; i < ui_audit().area_count; ++i) {
            const std::string name = ui_audit().areas[static_cast<std::size_t>(i)].name.data();
            if (name.rfind("label: ", 0) != 0) continue;
            ++labels;
            CHECK(name.find("...") == std::string::npos);
        }
        CHECK(labels == 4);
        t.xdo("windowsize $W 500 900");
        t.frames(30);
        t.shot("9_500x900");
        REQUIRE(t.frame.width == 500);
        REQUIRE(t.frame.height == 900);
        const Rect& view = st.view_region;
        CHECK(view.width() * view.height() > 0.5f);
        for (const auto& box : ui_checks::character_boxes(t.app, 500, 900)) {
            CAPTURE(box.name);
            CHECK(0.5f * (box.rect.y0 + box.rect.y1) < view.y1 * 900);
        }
        // The panels tile: no two overlap.
        const auto windows = ui_checks::drawn_windows();
        for (std::size_t a = 0; a < windows.size(); ++a)
            for (std::size_t b = a + 1; b < windows.size(); ++b)
                if (windows[a].name.rfind("##", 0) != 0 && windows[b].name.rfind("##", 0) != 0)
                    CHECK_MESSAGE(!windows[a].rect.overlaps(windows[b].rect),
                                  windows[a].name << " overlaps " << windows[b].name);
        t.xdo("windowsize $W 1280 720");
        t.frames(10);
    }
    {
        INFO("10. save never overwrites; the facing reads no -0");
        const std::string model = t.folder + "/trained.tdbn";
        std::snprintf(st.model_path.data(), st.model_path.size(), "%s", model.c_str());
        for (int k = 0; k < 2; ++k) {
            const auto save = find_text("Model", "save shown");
            REQUIRE(save);
            t.click(0.5f * (save->rect.x0 + save->rect.x1), 0.5f * (save->rect.y0 + save->rect.y1));
        }
        CHECK(fs::exists(model));
        CHECK(fs::exists(t.folder + "/trained-001.tdbn"));
        const auto heading = find_text("Gait", "heading");
        REQUIRE(heading);
        CHECK(std::string(heading->text.data()).find("-0,") == std::string::npos);
    }
    ui_audit().enabled = false;
}
