#include "app/lanes.h"

#include <cmath>
#include <numbers>

#include "render/renderer.h"

namespace tdbn::viewer {

void Lanes::place(const Simulation& simulation, bool side_by_side, double dt) {
    constexpr double kPlacementSeconds = 0.4;
    constexpr float kSpacing = 1.5f;  // metres between the lanes
    const int n = simulation.count();
    const bool snap = !placed_ || static_cast<int>(shifts_.size()) != n;
    shifts_.resize(static_cast<std::size_t>(n), glm::vec3(0.0f));
    placed_ = side_by_side;
    if (!side_by_side) return;
    glm::vec2 centre(0.0f), facing(0.0f);
    for (int i = 0; i < n; ++i) {
        const Character& c = simulation.character(i);
        const glm::vec3 root = to_glm(c.root_position());
        centre += glm::vec2(root.x, root.z) / static_cast<float>(n);
        const double a = (c.start_facing() + c.heading()) * std::numbers::pi / 180.0;
        facing += glm::vec2(static_cast<float>(std::sin(a)), static_cast<float>(std::cos(a)));
    }
    const float a = std::atan2(facing.x, facing.y);
    const glm::vec2 lane_axis(std::cos(a), -std::sin(a));  // the group's right; +x at facing 0
    const float k = snap ? 1.0f : static_cast<float>(1.0 - std::exp(-dt / kPlacementSeconds));
    for (int i = 0; i < n; ++i) {
        const float lane = (static_cast<float>(i) - 0.5f * static_cast<float>(n - 1)) * kSpacing;
        const glm::vec3 root = to_glm(simulation.character(i).root_position());
        const glm::vec2 target = centre + lane * lane_axis - glm::vec2(root.x, root.z);
        glm::vec3& p = shifts_[static_cast<std::size_t>(i)];
        p += k * (glm::vec3(target.x, 0.0f, target.y) - p);
    }
}

glm::vec3 Lanes::offset(int i, bool side_by_side) const {
    return side_by_side && i < static_cast<int>(shifts_.size())
               ? shifts_[static_cast<std::size_t>(i)]
               : glm::vec3(0.0f);
}

}  // namespace tdbn::viewer
