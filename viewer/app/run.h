#pragma once
// The viewer's main loops: the same ViewerApp, renderer and UI on two platforms.
#include "app/frame.h"
#include "app/viewer_app.h"

namespace tdbn::viewer {

// In a GLFW window until it is closed (or --frames are done). Returns the exit code.
int run_window(const ViewerOptions& options);

// One frame in the window, as run_window draws it (not yet swapped): the events since the last
// (key events through the platform's callbacks), then viewer_frame. `last` is the time of the
// previous frame (Window::time), updated here. False when the user asked to quit.
bool window_frame(Window& window, ViewerApp& app, FrameInput& frame, double& last);

// Offscreen (OSMesa, no display): --frames frames (300 when 0), one model step each, written as
// PNG to options.out (and frames.mp4 when ffmpeg is installed), or the contact sheet when
// options.contact_sheet is set. Returns the exit code.
int run_headless(const ViewerOptions& options);

// One displayed frame without a window, as run_headless draws it: the panels' state (when
// `ui`), the simulation, the scene, the panels over it, and the Export panel's recording.
// Needs a current GL context and, with `ui`, the ImGui context (ui_create, ui_gl_init).
void headless_frame(ViewerApp& app, int width, int height, double dt, bool ui);

}  // namespace tdbn::viewer
