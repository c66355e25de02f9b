#pragma once
// The Clip panel (ui/clip_panel.cpp), an entry of the panel table in ui/panels.cpp: open a
// captured clip, play, pause and scrub it, and read the model's analysis of it.

#include "ui/panels.h"

namespace tdbn::viewer {

// Draws the panel's contents (inside the window the layout gives it).
void clip_panel(UiState& state, const UiView& view);

}  // namespace tdbn::viewer
