#include "ui/layout.h"

#include <algorithm>
#include <cmath>

namespace tdbn::viewer {
namespace {

// Column widths: a share of the display within bounds, narrowed together when the 3-D view
// would be left less than 30% of the width.
void column_widths(const LayoutInput& in, bool left_used, bool right_used, float& left,
                   float& right) {
    left = left_used ? std::clamp(0.24f * in.width, 200.0f, 300.0f) : 0.0f;
    right = right_used ? std::clamp(0.30f * in.width, 180.0f, 420.0f) : 0.0f;
    const float gaps = in.margin * (2.0f + (left_used ? 1.0f : 0.0f) + (right_used ? 1.0f : 0.0f));
    const float room = in.width - gaps - 0.30f * in.width;
    if (left + right > room && left + right > 0) {
        const float k = std::max(room, 0.0f) / (left + right);
        left *= k;
        right *= k;
    }
}

// Its contents' height, or a guess before it has been drawn.
float expanded_height(const PanelState& s) {
    return s.wanted_height > 0 ? s.wanted_height : 120.0f;
}

// Stacks one column's docked panels from the top; when they do not fit, the expanded ones give
// up height in proportion to what they have above their minimum (and then scroll).
void stack_column(const LayoutInput& in, Column column, const Rect& area, const PanelSpec* specs,
                  const PanelState* states, int count, Layout& out) {
    float heights[kMaxPanels] = {};
    float total = 0, give = 0;
    int docked = 0, fill = -1;
    for (int i = 0; i < count; ++i) {
        const PanelState& s = states[i];
        if (specs[i].column != column || !s.shown || s.floating) continue;
        ++docked;
        if (s.collapsed)
            heights[i] = in.title_height;
        else if (specs[i].fill && fill < 0)
            fill = i, heights[i] = specs[i].min_height;
        else
            heights[i] = expanded_height(s),
            give += std::max(heights[i] - specs[i].min_height, 0.0f);
        total += heights[i];
    }
    if (docked == 0) return;
    const float room = area.height() - in.margin * static_cast<float>(docked + 1);
    if (total > room && give > 0) {
        const float k = std::min(1.0f, (total - room) / give);
        for (int i = 0; i < count; ++i)
            if (heights[i] > 0 && i != fill && !states[i].collapsed && specs[i].column == column &&
                states[i].shown && !states[i].floating)
                heights[i] -= k * std::max(heights[i] - specs[i].min_height, 0.0f);
        total = 0;
        for (int i = 0; i < count; ++i)
            if (specs[i].column == column && states[i].shown && !states[i].floating)
                total += heights[i];
    }
    if (fill >= 0) heights[fill] += std::max(room - total, 0.0f);
    float y = area.y0 + in.margin;
    for (int i = 0; i < count; ++i) {
        if (specs[i].column != column || !states[i].shown || states[i].floating) continue;
        out.panels[static_cast<std::size_t>(i)] = {area.x0, y, area.x1, y + heights[i]};
        y += heights[i] + in.margin;
    }
}

// The free rectangle (edges on the display's and the panels' edges) in which content of the
// given aspect shows largest (the larger area breaks ties), among those from the top margin to
// the bottom one when `full_height`.
Rect free_region(const LayoutInput& in, const Rect* blocked, int n, bool full_height,
                 float& best_scale) {
    float xs[2 * kMaxPanels + 2], ys[2 * kMaxPanels + 2];
    int nx = 0, ny = 0;
    xs[nx++] = in.margin;
    xs[nx++] = in.width - in.margin;
    ys[ny++] = in.margin;
    ys[ny++] = in.height - in.margin;
    for (int i = 0; i < n; ++i) {
        xs[nx++] = std::clamp(blocked[i].x0 - in.margin, 0.0f, in.width),
        xs[nx++] = std::clamp(blocked[i].x1 + in.margin, 0.0f, in.width);
        if (full_height) continue;
        ys[ny++] = std::clamp(blocked[i].y0 - in.margin, 0.0f, in.height),
        ys[ny++] = std::clamp(blocked[i].y1 + in.margin, 0.0f, in.height);
    }
    std::sort(xs, xs + nx);
    std::sort(ys, ys + ny);
    Rect best{in.margin, in.margin, in.margin, in.margin};
    float best_area = -1;
    best_scale = -1;
    const float aspect = std::max(in.content_aspect, 0.05f);
    for (int a = 0; a < nx; ++a)
        for (int b = a + 1; b < nx; ++b)
            for (int c = 0; c < ny; ++c)
                for (int d = c + 1; d < ny; ++d) {
                    const Rect r{xs[a], ys[c], xs[b], ys[d]};
                    const float scale = std::min(r.height(), r.width() / aspect),
                                area = r.width() * r.height();
                    if (scale < best_scale || (scale == best_scale && area <= best_area)) continue;
                    bool free = true;
                    for (int i = 0; i < n && free; ++i) free = !r.overlaps(blocked[i]);
                    if (!free) continue;
                    best = r;
                    best_scale = scale;
                    best_area = area;
                }
    return best;
}

// The region between the columns, unless a rectangle elsewhere (under a short column, beside a
// floating panel) shows the characters more than a quarter larger: a view that keeps its place
// as panels open and close.
Rect view_region(const LayoutInput& in, const Rect* blocked, int n) {
    float between = 0, anywhere = 0;
    const Rect tall = free_region(in, blocked, n, true, between);
    const Rect any = free_region(in, blocked, n, false, anywhere);
    return between > 0 && between * 1.25f >= anywhere ? tall : any;
}

// The rectangles the two columns of docked panels stack in, and the free area left for the
// view and the floating panels: beside the columns, or above them in a tall window (where the
// columns stand side by side under the view, which keeps the top of the window).
void dock_areas(const LayoutInput& in, const PanelSpec* specs, const PanelState* states, int count,
                Layout& out, Rect* columns, Rect& free) {
    bool used[2] = {false, false};
    for (int i = 0; i < count; ++i)
        if (states[i].shown && !states[i].floating) used[specs[i].column == Column::kRight] = true;
    if (layout_is_tall(in)) {
        const float top = std::round(in.height * kTallViewShare), m = in.margin;
        const bool both = used[0] && used[1];
        const float half = both ? 0.5f * (in.width - 3 * m) : in.width - 2 * m;
        out.left_width = used[0] ? half : 0.0f;
        out.right_width = used[1] ? half : 0.0f;
        columns[0] = {m, top, m + out.left_width, in.height};
        columns[1] = {in.width - m - out.right_width, top, in.width - m, in.height};
        free = {0.0f, 0.0f, in.width, top - m};
        return;
    }
    column_widths(in, used[0], used[1], out.left_width, out.right_width);
    columns[0] = {in.margin, 0.0f, in.margin + out.left_width, in.height};
    columns[1] = {in.width - in.margin - out.right_width, 0.0f, in.width - in.margin, in.height};
    free = {used[0] ? columns[0].x1 + in.margin : 0.0f, 0.0f,
            used[1] ? columns[1].x0 - in.margin : in.width, in.height};
}

}  // namespace

bool layout_is_tall(const LayoutInput& in) { return in.height > kTallAspect * in.width; }

void layout_compute(const LayoutInput& in, const PanelSpec* specs, const PanelState* given,
                    int count, Layout& out) {
    count = std::min(count, kMaxPanels);
    PanelState states[kMaxPanels];
    std::copy(given, given + count, states);
    out.redocked = {};
    Rect columns[2], free;
    for (int pass = 0; pass < 2; ++pass) {
        dock_areas(in, specs, states, count, out, columns, free);
        // A floating panel stays in the free area, out of the columns' way; one that the free
        // area cannot hold across docks again.
        bool redocked = false;
        for (int i = 0; i < count; ++i)
            if (states[i].shown && states[i].floating && free.width() < kMinFloatingWidth)
                states[i].floating = false, out.redocked[static_cast<std::size_t>(i)] = true,
                redocked = true;
        if (!redocked) break;
    }
    stack_column(in, Column::kLeft, columns[0], specs, states, count, out);
    stack_column(in, Column::kRight, columns[1], specs, states, count, out);
    Rect blocked[kMaxPanels];
    int n = 0;
    for (int i = 0; i < count; ++i) {
        if (!states[i].shown) continue;
        Rect& r = out.panels[static_cast<std::size_t>(i)];
        if (states[i].floating) {
            const Rect& f = states[i].rect;
            const float w = std::min(f.width(), free.width()),
                        h = std::min(f.height(), free.height());
            const float x = std::clamp(f.x0, free.x0, free.x1 - w),
                        y = std::clamp(f.y0, free.y0, free.y1 - h);
            r = {x, y, x + w, y + h};
        }
        blocked[n++] = r;
    }
    out.floating_area = free;
    const Rect view = view_region(in, blocked, n);
    const float hint = std::min(in.hint_height, 0.25f * view.height());
    out.view = {view.x0, view.y0, view.x1, view.y1 - hint};
    out.hint = {view.x0, view.y1 - hint, view.x1, view.y1};
}

}  // namespace tdbn::viewer
