#pragma once
// Where the shown characters head: A or Left turns the target heading left, D or Right right. A
// press turns it by a tap's degrees; a key held longer than a tap then keeps it a lead ahead of
// the facing, so the body turns at its bounded rate and stops soon after the key is let go. A
// clicked goal on the floor steers towards it until the keys take over or the characters arrive.
// The Gait panel's slider sets the heading outright (the app passes it in).

#include <glm/glm.hpp>
#include <optional>

#include "platform/window.h"

namespace tdbn::viewer {

// The characters the heading steers, as the steering sees them.
struct Walker {
    glm::vec3 centre{0.0f};   // where they are drawn (the group's centre side by side), metres
    double start_facing = 0;  // the facing headings are relative to, world degrees about +y
    double heading = 0;       // their facing now, degrees from start_facing
};

class Steering {
  public:
    // A point of the floor (x, z) to walk to.
    void set_goal(const glm::vec2& point) { goal_ = point; }
    const std::optional<glm::vec2>& goal() const { return goal_; }
    // The target heading (degrees, within -180..180) after this frame's turn keys (`dt` seconds
    // times a held key) and the goal, from `heading`.
    float steer(const InputState& input, double dt, float heading, const Walker& walker);

  private:
    std::optional<glm::vec2> goal_;
    double turn_held_seconds_ = 0;  // how long the turn key now held has been down
};

}  // namespace tdbn::viewer
