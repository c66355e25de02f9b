#include "app/steering.h"

#include <cmath>
#include <numbers>

namespace tdbn::viewer {

float Steering::steer(const InputState& in, double dt, float heading, const Walker& w) {
    constexpr float kTap = 15.0f, kLead = 20.0f;
    constexpr double kTapSeconds = 0.25;  // a tap as people press it lasts 100-150 ms
    constexpr double kArrived = 0.6;      // metres from a clicked goal at which the walk there ends
    if (in.turn_held != 0 || in.turn_presses != 0) goal_.reset();  // the keys take over
    if (goal_) {
        const double dx = goal_->x - w.centre.x, dz = goal_->y - w.centre.z;
        if (std::hypot(dx, dz) < kArrived)
            goal_.reset();
        else
            heading =
                static_cast<float>(std::atan2(dx, dz) * 180.0 / std::numbers::pi - w.start_facing);
    }
    heading += kTap * static_cast<float>(in.turn_presses);
    if (in.turn_presses != 0 || in.turn_held == 0)
        turn_held_seconds_ = 0;
    else
        turn_held_seconds_ += dt;
    if (in.turn_held != 0 && turn_held_seconds_ > kTapSeconds)
        heading = static_cast<float>(w.heading) + kLead * static_cast<float>(in.turn_held);
    return static_cast<float>(std::remainder(static_cast<double>(heading), 360.0));
}

}  // namespace tdbn::viewer
