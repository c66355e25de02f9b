#include "app/frame.h"

namespace tdbn::viewer {
namespace {

// While the stages are timed: each run of ImGui's draw lists waits for its rasterisation.
void after_ui_part(bool plots, int vertices, void* context) {
    ViewerApp& app = *static_cast<ViewerApp*>(context);
    app.finish_gl();
    app.stages().lap(plots ? FrameStage::kPlotsRender : FrameStage::kUiRender);
    app.stages().count_vertices(plots, vertices);
}

}  // namespace

void viewer_frame(ViewerApp& app, const FrameInput& f) {
    FrameStages& stages = app.stages();
    bool ui_has_mouse = false;
    if (f.ui) {
        if (f.headless)
            ui_new_frame_headless(f.width, f.height, f.dt);
        else
            ui_new_frame();
        app.set_ui_texture(ui_font_texture());
        ui_has_mouse = ui_draw(app.state(), app.view());
    }
    stages.lap(FrameStage::kUiBuild);
    app.update(f.dt, f.input, ui_has_mouse, f.width, f.height);
    app.render(f.width, f.height);
    if (stages.enabled()) app.finish_gl();
    stages.lap(FrameStage::kScene);
    if (f.ui && stages.enabled())
        ui_render_parts(after_ui_part, &app);
    else if (f.ui)
        ui_render();
    app.after_frame(f.width, f.height);
    stages.lap(FrameStage::kCapture);
}

}  // namespace tdbn::viewer
