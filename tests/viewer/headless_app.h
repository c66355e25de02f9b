#pragma once
// A ViewerApp on an OSMesa context for tests, with or without the ImGui panels, stepped frame
// by frame as tdbn-viewer --headless does.

#include <imgui.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "app/frame.h"
#include "app/run.h"
#include "platform/offscreen.h"
#include "render/gl_api.h"
#include "test_support.h"
#include "ui/panels.h"

namespace {

using namespace tdbn::viewer;

constexpr int kWidth = 320, kHeight = 240;

// A text field of the panels' state set as a user would type it.
template <std::size_t N>
void set_text(std::array<char, N>& field, const std::string& text) {
    std::snprintf(field.data(), N, "%s", text.c_str());
}

// A path under the temporary directory, of this process, with nothing there yet.
inline std::filesystem::path fresh_dir(const std::string& name) {
    const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                    ("tdbn_viewer_test_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    return d;
}

// Dear ImGui's heap use, counted like operator new's.
long g_imgui_allocations = 0;
void* counted_alloc(std::size_t size, void*) {
    ++g_imgui_allocations;
    return std::malloc(size);
}
void counted_free(void* p, void*) { std::free(p); }

struct Headless {
    Offscreen context;
    ViewerApp app;
    std::string error;
    bool ok = false, ui = false;

    Headless(const std::string& commands, bool with_ui = false, bool side_by_side = false,
             int width = kWidth, int height = kHeight, const std::string& headings = "")
        : Headless(options(commands, with_ui, side_by_side, headings), with_ui, width, height) {}
    // With options of the caller's (e.g. a clip to play: ViewerOptions::clip).
    Headless(const ViewerOptions& o, bool with_ui, int width, int height)
        : ui(with_ui), width_(width), height_(height) {
        ok = context.open(width, height, error) &&
             tdbn::gl::gl_load(&Offscreen::proc_address).empty();
        if (ok && ui) {
            ImGui::SetAllocatorFunctions(counted_alloc, counted_free);
            ui_create();
            ok = ui_gl_init();
        }
        ok = ok && app.init(o, error);
    }
    // The tests' options: scripted commands, one model step per frame, the tests' data folder.
    static ViewerOptions options(const std::string& commands, bool with_ui = false,
                                 bool side_by_side = false, const std::string& headings = "") {
        ViewerOptions o;
        o.commands = commands;
        o.headings = headings;
        o.frames = 100000;
        o.no_plots = !with_ui;
        o.side_by_side = side_by_side;
        o.data = tdbn::test::cmu_dir_configured() +
                 "/35";  // the tests' data folder, never the viewer's own search
        return o;
    }
    ~Headless() {
        if (ok) app.shutdown();
        if (ui) {
            ui_gl_shutdown();
            ui_destroy();
        }
    }
    // One displayed frame, as tdbn-viewer --headless draws it.
    void frame() { headless_frame(app, width_, height_, 1.0 / 40.0, ui); }
    // One frame with the mouse at pixel (x, y), its left button down or up.
    void frame_with_mouse(double x, double y, bool left) {
        FrameInput f;
        f.width = width_;
        f.height = height_;
        f.dt = 1.0 / 40.0;
        f.ui = ui;
        f.headless = true;
        f.input.mouse_x = x;
        f.input.mouse_y = y;
        f.input.left = left;
        viewer_frame(app, f);
    }
    // Steps until the app has made `step` model steps, rendering each frame.
    void run_to(int step) {
        while (app.view().step < step) frame();
    }
    int width_, height_;
    std::vector<unsigned char> pixels() {
        std::vector<unsigned char> rgb;
        app.read_pixels(width_, height_, rgb);
        return rgb;
    }
};

}  // namespace
