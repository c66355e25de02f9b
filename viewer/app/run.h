#pragma once
// Runs the viewer in a window until it is closed (or --frames are done). Returns the exit code.
#include "app/viewer_app.h"

namespace tdbn::viewer {
int run_window(const ViewerOptions& options);
}
