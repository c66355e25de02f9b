#include "app/run.h"

#include <cstdio>

#include "render/gl_api.h"

namespace tdbn::viewer {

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
        InputState input;
        double last = window.time();
        int w = 0, h = 0;
        while (!window.should_close() && !app.finished()) {
            window.poll(input);
            if (input.quit) break;
            const double now = window.time();
            const double dt = now - last;
            last = now;
            window.imgui_new_frame();
            ui_new_frame();
            const bool ui_mouse = ui_draw(app.state(), app.view());
            app.update(dt, input, ui_mouse);
            window.framebuffer_size(w, h);
            app.render(w, h);
            ui_render();
            app.capture_frame(w, h);
            if (app.screenshot_requested()) {
                const std::string path = "tdbn-screenshot-" + std::to_string(app.view().step) + ".png";
                if (app.save_screenshot(path, w, h, error)) app.view().message = "saved " + path;
                else app.view().message = error;
            }
            window.swap();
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
