#pragma once
// Where the panels go: one function of the display size and of each panel's state (shown,
// collapsed, moved by the user, the height of its contents), recomputed every frame. Panels
// stack in a left and a right column, at the top; in a tall window the two columns stand side
// by side under the 3-D view, which keeps the top kTallViewShare of the window. A panel grows
// with its contents up to what its column has left, then scrolls; one panel per column may fill
// the column's remaining height. A panel the user moved floats in the area the columns leave
// free, so it never covers a docked panel. The 3-D view is the free rectangle that shows the
// characters largest; a one-line hint runs along its bottom. Adding a panel is adding an entry to
// the caller's table. No ImGui here, no allocation.

#include <array>

namespace tdbn::viewer {

struct Rect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    float width() const { return x1 - x0; }
    float height() const { return y1 - y0; }
    bool overlaps(const Rect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
    bool contains(const Rect& o, float slack = 0.5f) const {
        return o.x0 >= x0 - slack && o.x1 <= x1 + slack && o.y0 >= y0 - slack && o.y1 <= y1 + slack;
    }
};

enum class Column { kLeft, kRight };

// A panel as the layout sees it.
struct PanelSpec {
    const char* name;  // its window title
    Column column;
    bool fill = false;      // takes the height its column has left (at least min_height)
    float min_height = 90;  // expanded: below this it scrolls rather than shrinks
};

// A panel's state, kept from frame to frame by the UI.
struct PanelState {
    bool shown = true;        // false: not drawn (e.g. the plots unticked)
    bool collapsed = false;   // title bar only
    bool floating = false;    // moved by the user: stays where it was put, kept inside the window
    Rect rect;                // floating: where it is, as last drawn
    float wanted_height = 0;  // its contents' height, expanded, as last drawn (0: not known yet)
    bool held = false;        // the left button went down on its title bar and is still down
    bool hovered = false;     // the mouse was over it (not over a window above it), last drawn
};

inline constexpr int kMaxPanels = 12;
// A window taller than kTallAspect times its width is tall: the panels go under the view.
inline constexpr float kTallAspect = 1.25f;
inline constexpr float kTallViewShare = 0.6f;
// A floating panel narrower than this would not be usable: it docks again instead.
inline constexpr float kMinFloatingWidth = 160.0f;

struct LayoutInput {
    float width = 0, height = 0;  // the display
    float title_height = 19;      // of a collapsed panel
    float hint_height = 20;       // the hint line under the 3-D view
    float margin = 8;             // between panels and around them
    float content_aspect = 0.5f;  // width over height of what the 3-D view shows
};

struct Layout {
    std::array<Rect, kMaxPanels> panels{};  // where each shown panel goes
    Rect view;                              // the 3-D view's region (above the hint)
    Rect hint;                              // the hint line
    float left_width = 0, right_width = 0;  // the columns
    // Floating panels the free area cannot hold: laid out docked (the caller docks them).
    std::array<bool, kMaxPanels> redocked{};
    Rect floating_area;  // where floating panels are kept: what the columns leave free
};

// Whether the display is tall (the panels go under the view).
bool layout_is_tall(const LayoutInput& in);

// Fills `out` for `count` panels (count <= kMaxPanels).
void layout_compute(const LayoutInput& in, const PanelSpec* specs, const PanelState* states,
                    int count, Layout& out);

}  // namespace tdbn::viewer
