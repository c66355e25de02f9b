#include "app/frame.h"

namespace tdbn::viewer {

void viewer_frame(ViewerApp& app, const FrameInput& f) {
    bool ui_has_mouse = false;
    if (f.ui) {
        if (f.headless) ui_new_frame_headless(f.width, f.height, f.dt);
        else ui_new_frame();
        ui_has_mouse = ui_draw(app.state(), app.view());
    }
    app.update(f.dt, f.input, ui_has_mouse, f.width, f.height);
    app.render(f.width, f.height);
    if (f.ui) ui_render();
    app.after_frame(f.width, f.height);
}

}  // namespace tdbn::viewer
