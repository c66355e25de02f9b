#include "app/lanes.h"

#include <cmath>
#include <numbers>

#include "render/renderer.h"

namespace tdbn::viewer {

void Lanes::place(const Simulation& simulation, bool side_by_side, double dt) {
    constexpr double kPlacementSeconds = 0.4;
    constexpr double kRateSeconds = 1.0;  // the time over which the target's motion is averaged
    constexpr float kSpacing = 1.5f;      // metres between the lanes
    const int n = simulation.count();
    const bool snap = !placed_ || static_cast<int>(shifts_.size()) != n;
    shifts_.resize(static_cast<std::size_t>(n), glm::vec3(0.0f));
    rates_.resize(static_cast<std::size_t>(n), glm::vec3(0.0f));
    targets_.resize(static_cast<std::size_t>(n), glm::vec3(0.0f));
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
    const float k_rate = static_cast<float>(1.0 - std::exp(-dt / kRateSeconds));
    for (int i = 0; i < n; ++i) {
        const float lane = (static_cast<float>(i) - 0.5f * static_cast<float>(n - 1)) * kSpacing;
        const glm::vec3 root = to_glm(simulation.character(i).root_position());
        const glm::vec2 t2 = centre + lane * lane_axis - glm::vec2(root.x, root.z);
        const glm::vec3 target(t2.x, 0.0f, t2.y);
        const auto u = static_cast<std::size_t>(i);
        glm::vec3& p = shifts_[u];
        glm::vec3& rate = rates_[u];
        // The target's own steady motion (one model outrunning another, the group turning),
        // averaged over about a second so a stride's sway hardly shows in it, is followed as it
        // goes; what is left eases in with kPlacementSeconds, the body keeping its sway.
        if (snap) {
            rate = glm::vec3(0.0f);
        } else if (dt > 0) {
            rate += k_rate * ((target - targets_[u]) / static_cast<float>(dt) - rate);
        }
        const glm::vec3 predicted = p + rate * static_cast<float>(dt);
        p = predicted + k * (target - predicted);
        targets_[u] = target;
    }
}

glm::vec3 Lanes::offset(int i, bool side_by_side) const {
    return side_by_side && i < static_cast<int>(shifts_.size())
               ? shifts_[static_cast<std::size_t>(i)]
               : glm::vec3(0.0f);
}

}  // namespace tdbn::viewer
