#include "synthesis/turn_servo.h"

#include <algorithm>
#include <cmath>

namespace tdbn {

void TurnServo::reset() { achieved_ = 0, integral_ = 0; }

double TurnServo::input(double asked) const {
    const double error = asked - achieved_;
    return std::clamp(asked + gains_.proportional * error + gains_.integral * integral_,
                      -gains_.limit, gains_.limit);
}

void TurnServo::update(double asked, double achieved, double dt) {
    const double a = 1.0 - std::exp(-dt / gains_.smoothing_seconds);
    achieved_ += a * (achieved - achieved_);
    // Anti-windup: the integral term alone never exceeds the input's range.
    const double bound = gains_.integral > 0 ? gains_.limit / gains_.integral : 0;
    integral_ = std::clamp(integral_ + (asked - achieved_) * dt, -bound, bound);
}

}  // namespace tdbn
