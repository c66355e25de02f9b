#pragma once
// Gait cycles: the cadence of captured motion, the rules that follow from it, per-stride
// amplitudes, and the stability of a long generated run (method.md section 8: the gait neither
// dies out nor explodes). All motions at the model's step rate.

#include <vector>

#include "gait/gait_vocabulary.h"
#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn {

// The stride period (steps) of a clip: the first autocorrelation peak, past the first zero
// crossing, of each hip's flexion angle (rig_flexion_channel; unwrapped in time, so an Euler angle
// near its +-180 wrap counts once per swing), refined to a fraction of a step, averaged over both
// legs.
// -1 when the clip is too short to show a full stride or lacks the femur channels, and when
// neither hip swings through kMinStrideSwingDegrees (a body standing still: the autocorrelation of
// a residual tremor of hundredths of a degree has peaks too).
double stride_period_steps(const Skeleton& skeleton, const Motion& motion);
inline constexpr double kMinStrideSwingDegrees = 2.0;

// Rules of the evaluation that depend on the data's cadence, from the stride period of each
// gait (the median over its clips). Strides vary by about 5 % within a gait (subject 35's runs:
// 28.7 to 31.9 steps), hence the margins.
struct CadenceRules {
    int recogniser_window = 32;  // 1.05 x the fastest gait's stride, rounded up: a whole stride
    int settle_steps = 45;       // the slowest gait's stride: strides starting sooner after a
                                 // command change are transitional
    int min_stride_steps =
        20;  // 2/3 of the fastest gait's stride: femur peaks at least this far apart
};
CadenceRules cadence_rules(const std::vector<double>& stride_period_per_gait);

// One gait cycle of a channel: frames [begin, end] and the channel's max - min over them.
struct Cycle {
    int begin = 0, end = 0;
    double amplitude = 0;
};

// The successive cycles of `cycle_channel` in frames [begin, end), measured on `channel`: a
// cycle runs from one local maximum of `cycle_channel` to the next at least `min_period` frames
// later. Segmenting foot RX by the femur RX of the same leg (one clean peak per stride) keeps the
// foot's secondary hump from splitting a stride in two.
std::vector<Cycle> cycle_amplitudes(const Motion& motion, int channel, int cycle_channel,
                                    int min_period, int begin = 0, int end = -1);

// lfoot RX and rfoot RX over every stride from frame `begin` on, both legs, strides cut at the
// femur RX peaks of the same leg, at least `min_period` steps apart. Empty when the skeleton lacks
// those channels.
std::vector<Cycle> stride_foot_amplitudes(const Skeleton& skeleton, const Motion& motion,
                                          int begin = 0, int min_period = 20);

// Stability of a long run: every stride's foot RX amplitude over `reference` (the training
// data's mean), for all strides and for the settled ones, which begin at least
// `rules.settle_steps` after the last change of `commands`.
struct Stability {
    double min = 0, max = 0, within = 0;  // all strides; within: share in [0.5, 1.5]
    double settled_min = 0, settled_max = 0, settled_within = 0;
    int strides = 0, settled = 0;
};
Stability stability_measure(const Skeleton& skeleton, const Motion& motion,
                            const std::vector<GaitCommand>& commands, double reference,
                            const CadenceRules& rules, int begin = 50);

}  // namespace tdbn
