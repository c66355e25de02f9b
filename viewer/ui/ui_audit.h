#pragma once
// What the panels drew in the last frame, for tests: each piece of text with its rectangle and
// the part of its window in which it shows whole, the named drawing areas (plots, the timeline),
// and each window's rectangle. Off unless enabled; fixed storage, cleared by ui_draw at the start
// of a frame.

#include <array>

#include "ui/layout.h"

namespace tdbn::viewer {

struct UiTextRecord {
    std::array<char, 32> window{};
    std::array<char, 96> text{};  // its first 95 characters
    Rect rect;                    // the text, or the item that holds it (pixels)
    Rect visible;                 // where it shows whole: beyond this it is clipped
    bool scrolls = false;         // the window scrolls vertically (out of view is not clipped)
};

struct UiAreaRecord {
    std::array<char, 32> name{};
    Rect rect;  // pixels
};

struct UiWindowRecord {
    std::array<char, 32> name{};
    Rect rect;  // where ImGui puts the window (pixels), title bar included; off screen too
};

struct UiAudit {
    bool enabled = false;
    std::array<char, 32> window{};  // the window being drawn (audit_window), named in records
    bool overflow = false;          // more than fit were drawn
    int text_count = 0, area_count = 0, window_count = 0;
    std::array<UiTextRecord, 384> texts;
    std::array<UiAreaRecord, 32> areas;
    std::array<UiWindowRecord, 24> windows;
};

UiAudit& ui_audit();

}  // namespace tdbn::viewer
