#include "app/scene_pass.h"

#include <algorithm>
#include <cmath>

namespace tdbn::viewer {

ScenePass::ScenePass() : shadows_(kMaxSeries + 1) {  // a shadow per shown character, the goal's
    covered_.reserve(kPanelCount);
    visible_.reserve(4 * kPanelCount * kPanelCount);  // at most (2 n + 1) strips of n + 1 spans
}

void ScenePass::draw_ground(Renderer& renderer, const UiState& state, float ground, int w, int h) {
    covered_.clear();
    if (state.layout_ready)
        for (const PanelState& p : state.panels)
            if (p.shown && !p.collapsed && p.rect.width() > 16 && p.rect.height() > 16)
                covered_.push_back({p.rect.x0, p.rect.y0, p.rect.x1, p.rect.y1});
    uncovered_rects(w, h, covered_, visible_);
    if (covered_.empty()) visible_.clear();
    renderer.draw_ground(ground, shadows_, visible_);
}

void ScenePass::fill_panels(Renderer& renderer, const UiState& state, int w, int h) {
    if (!state.layout_ready || !state.panels_prefilled) return;
    panel_rects_.clear();
    const auto pixel = [](float v, int hi) {
        return std::clamp(static_cast<int>(std::lround(v)), 0, hi);
    };
    for (const PanelState& p : state.panels)
        if (p.shown && !p.collapsed) {
            const int x0 = pixel(p.rect.x0, w), x1 = pixel(p.rect.x1, w), y0 = pixel(p.rect.y0, h),
                      y1 = pixel(p.rect.y1, h);
            if (x1 > x0 && y1 > y0) panel_rects_.push_back({x0, h - y1, x1 - x0, y1 - y0});
        }
    const auto& c = state.panel_background;
    renderer.fill_rects(panel_rects_, glm::vec3(c[0], c[1], c[2]));
}

JointMarkers ScenePass::joint_markers(const UiState& state) const {
    if (forced_markers_ != JointMarkers::kOff) return forced_markers_;
    return state.show_joints ? JointMarkers::kDots : JointMarkers::kOff;
}

}  // namespace tdbn::viewer
