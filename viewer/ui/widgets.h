#pragma once
// The panels' small widgets (ui/ only): text that fits its line or is shortened with "..." and
// shows whole in a tooltip, items that flow onto the next line when the current one is full,
// and the status line. Each records what it drew in the audit (ui/ui_audit.h).

#include <imgui.h>

#include "ui/panels.h"

namespace tdbn::viewer::widgets {

// One line of text, shortened to the room left on the line (full text in a tooltip).
void text(const char* text, const ImVec4* colour = nullptr);
// printf-style into a fixed buffer, then text().
void textf(const char* format, ...) IM_FMTARGS(1);
void textf_coloured(const ImVec4& colour, const char* format, ...) IM_FMTARGS(2);
// Puts the next item on the current line when `width` fits there; returns whether it did.
bool flow(float width);
// Width of a widget with a frame around its label (buttons).
float button_width(const char* label);
bool button(const char* label, const ImVec2& size = ImVec2(0, 0));
bool checkbox(const char* label, bool* value);
bool radio(const char* label, int* value, int button_value, const ImVec4* colour = nullptr);
// `label` shortened into `out` (size bytes) so that it takes at most `width` pixels.
const char* shorten(const char* label, float width, char* out, int size);
// The panel's status: an error in red, a notice in green, wrapped onto as many lines as it
// needs (panels draw it at their top).
void status(const StatusLine& line);
// Text drawn on a canvas (plots) at `at`, shortened to end before `max_x`.
void canvas_text(ImDrawList* list, ImVec2 at, ImU32 colour, const char* text, float max_x);
// Names the window that the next records are drawn in (after its ImGui::Begin) and records where
// ImGui puts it.
void audit_window(const char* name);
// Records the last item as holding `text` (for items drawn without these helpers).
void audit_item(const char* text);
// Records `text` as drawn inside the last item's frame (a combo's choice), which shows whole
// within `frame_width` pixels from the item's left.
void audit_framed_text(const char* text, float frame_width);
// Records a named drawing area.
void audit_area(const char* name, ImVec2 a, ImVec2 b);

}  // namespace tdbn::viewer::widgets
