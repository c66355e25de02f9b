#pragma once
// One displayed frame, the same in the window and headless: the panels' state (when the UI is
// drawn), input and simulation, the scene, the panels over it, then screenshots and recording.
// Needs a current GL context and, with the UI, the ImGui context (ui_create, ui_gl_init).

#include "app/viewer_app.h"

namespace tdbn::viewer {

struct FrameInput {
    int width = 0, height = 0;
    double dt = 0;  // seconds since the last frame
    InputState input;
    bool ui = true;         // draw the panels
    bool headless = false;  // no platform backend: the display size and clock are set here
};

void viewer_frame(ViewerApp& app, const FrameInput& frame);

}  // namespace tdbn::viewer
