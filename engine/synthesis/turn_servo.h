#pragma once
// Steering a model with a learned turn (GaitCommand::turn_rate) to the heading rate it is asked.
// The model's answer to its turn input is strongly non-linear: its past holds its own heading
// rate, so a small input tips it into a turn well beyond the one asked, or none at all. The servo
// reads the heading rate the model generates (a moving average with the time constant
// smoothing_seconds) and feeds the model the asked rate corrected by a proportional and an
// integral term of the error, within +-limit. The turn itself stays
// the model's: the root is never rotated by hand. Deterministic; allocates nothing.

namespace tdbn {

// Chosen on the bundled style model's configuration trained with seed 2 (the bundled model is seed
// 1): asked 0 to +-90 degrees per second, 54 of its 56 walk and run cells came within 20 % (or 8
// degrees per second) with these, 15 without the servo (bench_turning).
struct TurnServoGains {
    double proportional = 2.0;       // input degrees per second per degree per second of error
    double integral = 1.0;           // the same, per second of error
    double limit = 180;              // |input| at most this, degrees per second (4 kTurnInputScale)
    double smoothing_seconds = 0.5;  // time constant of the achieved rate's moving average
};

class TurnServo {
  public:
    explicit TurnServo(TurnServoGains gains = {}) : gains_(gains) {}
    // Back to rest (no turn measured, nothing integrated).
    void reset();
    // The turn input for the next step, to reach `asked` degrees per second.
    double input(double asked) const;
    // After a step of `dt` seconds that generated `achieved` degrees per second under `asked`.
    void update(double asked, double achieved, double dt);
    double achieved() const { return achieved_; }  // smoothed, degrees per second

  private:
    TurnServoGains gains_;
    double achieved_ = 0, integral_ = 0;
};

}  // namespace tdbn
