#include "app/run.h"

#include <cstdio>

#include "app/frame.h"
#include "render/gl_api.h"

namespace tdbn::viewer {

bool window_frame(Window& window, ViewerApp& app, FrameInput& frame, double& last) {
    window.poll(frame.input);
    app.stages().lap(FrameStage::kEvents);
    if (frame.input.quit) return false;
    const double now = window.time();
    frame.dt = now - last;
    last = now;
    window.framebuffer_size(frame.width, frame.height);
    window.imgui_new_frame();
    viewer_frame(app, frame);
    return true;
}

int run_window(const ViewerOptions& o) {
    Window window;
    std::string error;
    if (!window.open(o.width, o.height, "tdbn-viewer", true, error)) {
        std::fprintf(stderr, "tdbn-viewer: error: %s\n", error.c_str());
        return 1;
    }
    if (const std::string missing = gl::gl_load(&Window::proc_address); !missing.empty()) {
        std::fprintf(stderr, "tdbn-viewer: error: OpenGL functions missing: %s\n", missing.c_str());
        window.close();
        return 1;
    }
    ui_create();
    window.imgui_init();
    ui_gl_init();
    ViewerApp app;
    int code = 0;
    if (!app.init(o, error)) {
        std::fprintf(stderr, "tdbn-viewer: error: %s\n", error.c_str());
        code = 1;
    } else {
        FrameInput frame;
        double last = window.time();
        int w = 0, h = 0;
        app.stages().start();
        while (!window.should_close() && !app.finished() &&
               window_frame(window, app, frame, last)) {
            window.swap();
            app.stages().lap(FrameStage::kSwap);
            app.stages().frame_done();
        }
        window.framebuffer_size(w, h);
        if (!app.write_outputs(w, h, error)) {
            std::fprintf(stderr, "tdbn-viewer: error: %s\n", error.c_str());
            code = 1;
        }
        app.shutdown();
    }
    ui_gl_shutdown();
    window.imgui_shutdown();
    ui_destroy();
    window.close();
    return code;
}

}  // namespace tdbn::viewer
