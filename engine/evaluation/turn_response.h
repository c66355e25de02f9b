#pragma once
// How a model with a learned turn (GaitCommand::turn_rate) answers the turn it is asked, against
// the turns its data makes. The achieved rate is read from the generator's own root: its heading
// (features/root_motion.h) over the settled steps, so no steering or foot planting is involved.

#include <vector>

#include "gait/gait_model.h"
#include "mocap/motion.h"

namespace tdbn {

struct TurnTrial {
    double commanded = 0;  // degrees per second
    double achieved = 0;   // mean heading rate over the settled steps, degrees per second
    double speed = 0;      // mean ground speed of the root over them, metres per second
    // Standard deviation of the heading rate over them, smoothed as the turn input is
    // (kTurnSmoothingSeconds): how steady the turn is, degrees per second.
    double wobble = 0;
    double skating = 0;  // toe speed in contact over them (foot_skating), metres per second
    // The same, placed on the ground as the tools show it (synthesis/locomotion.h: travel by the
    // model's root motion, planted feet, the model's own heading).
    double placed_skating = 0;
};

// The range of turns `clips` make (at the model's rate and skeleton): quantiles of their heading
// rate smoothed as the model's turn input is (kTurnSmoothingSeconds), degrees per second.
struct TurnRange {
    double p05 = 0, p50 = 0, p95 = 0, largest = 0;  // largest: of |rate|
    // Toe skating (foot_skating, m/s) over the stretches that turn at kTurningRate or more, and
    // the share of the clips' frames in them; 0 when none does.
    double turning_skating = 0, turning_share = 0;
};
inline constexpr double kTurningRate =
    20;  // degrees per second: a turn, not a straight line's sway
TurnRange turn_range(const GaitModel& model, const std::vector<Motion>& clips);
// The same for clips of `skeleton` whose root motion is taken over `span` frames (the model's
// frame step).
TurnRange turn_range(const Skeleton& skeleton, const RootChannels& root, int span,
                     const std::vector<Motion>& clips);

// Runs the model under `command` with each turn rate in `rates` for `settle + steps` steps and
// measures the last `steps`. Needs root motion and the rig's leg roles (fails otherwise).
Result<std::vector<TurnTrial>> turn_response(const GaitModel& model, GaitCommand command,
                                             const std::vector<double>& rates, int settle,
                                             int steps);

}  // namespace tdbn
