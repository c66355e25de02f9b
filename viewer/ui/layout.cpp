#include "ui/layout.h"

#include <algorithm>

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
void stack_column(const LayoutInput& in, Column column, float x0, float width,
                  const PanelSpec* specs, const PanelState* states, int count, Layout& out) {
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
    const float room = in.height - in.margin * static_cast<float>(docked + 1);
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
    float y = in.margin;
    for (int i = 0; i < count; ++i) {
        if (specs[i].column != column || !states[i].shown || states[i].floating) continue;
        out.panels[static_cast<std::size_t>(i)] = {x0, y, x0 + width, y + heights[i]};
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

}  // namespace

void layout_compute(const LayoutInput& in, const PanelSpec* specs, const PanelState* states,
                    int count, Layout& out) {
    count = std::min(count, kMaxPanels);
    bool used[2] = {false, false};
    for (int i = 0; i < count; ++i)
        if (states[i].shown && !states[i].floating) used[specs[i].column == Column::kRight] = true;
    column_widths(in, used[0], used[1], out.left_width, out.right_width);
    stack_column(in, Column::kLeft, in.margin, out.left_width, specs, states, count, out);
    stack_column(in, Column::kRight, in.width - in.margin - out.right_width, out.right_width, specs,
                 states, count, out);
    Rect blocked[kMaxPanels];
    int n = 0;
    for (int i = 0; i < count; ++i) {
        if (!states[i].shown) continue;
        Rect& r = out.panels[static_cast<std::size_t>(i)];
        if (states[i].floating) {
            // Kept inside the display.
            const Rect& f = states[i].rect;
            const float w = std::min(f.width(), in.width), h = std::min(f.height(), in.height);
            const float x = std::clamp(f.x0, 0.0f, in.width - w),
                        y = std::clamp(f.y0, 0.0f, in.height - h);
            r = {x, y, x + w, y + h};
        }
        blocked[n++] = r;
    }
    const Rect free = view_region(in, blocked, n);
    const float hint = std::min(in.hint_height, 0.25f * free.height());
    out.view = {free.x0, free.y0, free.x1, free.y1 - hint};
    out.hint = {free.x0, free.y1 - hint, free.x1, free.y1};
}

}  // namespace tdbn::viewer
