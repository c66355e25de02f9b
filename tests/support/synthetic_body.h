#pragma once
// A small synthetic body and its gaits, for tests that train models in seconds: a skeleton with
// the five body parts of the reference model (CMU names, Acclaim convention), and clips of a gait
// given by its cadence and swings.

#include <cmath>
#include <numbers>
#include <string>

#include "core/random.h"
#include "features/pose_features.h"
#include "mocap/motion.h"
#include "mocap/skeleton.h"

namespace tdbn::test {

inline constexpr double kPi = std::numbers::pi;

// A root, a spine, two arms and two legs (femur, tibia, foot, toes), CMU names, Acclaim
// convention: the five body parts of the reference model, smaller.
inline Skeleton synthetic_body() {
    SkeletonDesc d;
    d.name = "synthetic body";
    d.metres_per_unit = 0.0254 / 0.45;
    d.convention = EulerConvention::kFirstAppliedFirst;
    const auto joint = [&](const std::string& name, int parent, Vec3 offset,
                           std::vector<Channel> channels) {
        JointDesc j;
        j.name = name;
        j.parent = parent;
        j.offset = offset;
        j.channels = std::move(channels);
        d.joints.push_back(j);
        return static_cast<int>(d.joints.size()) - 1;
    };
    const std::vector<Channel> rx = {Channel::kRx}, rxz = {Channel::kRx, Channel::kRz};
    joint("root", -1, Vec3::Zero(),
          {Channel::kTx, Channel::kTy, Channel::kTz, Channel::kRx, Channel::kRy, Channel::kRz});
    const int back =
        joint("lowerback", 0, Vec3::Zero(), {Channel::kRx, Channel::kRy, Channel::kRz});
    const int neck = joint("lowerneck", back, Vec3(0, 8, 0), rxz);
    d.joints[static_cast<std::size_t>(neck)].end_site = Vec3(0, 3, 0);
    for (const std::string side : {"l", "r"}) {
        const double x = side == "l" ? 1.0 : -1.0;
        const int humerus = joint(side + "humerus", back, Vec3(3 * x, 7, 0), rxz);
        const int radius = joint(side + "radius", humerus, Vec3(0, -5, 0), rx);
        d.joints[static_cast<std::size_t>(radius)].end_site = Vec3(0, -4.5, 0);
        const int femur = joint(side + "femur", 0, Vec3(1.5 * x, 0, 0),
                                {Channel::kRx, Channel::kRy, Channel::kRz});
        const int tibia = joint(side + "tibia", femur, Vec3(0, -7.5, 0), rx);
        const int foot = joint(side + "foot", tibia, Vec3(0, -7.5, 0), rxz);
        const int toes = joint(side + "toes", foot, Vec3(0, -0.6, 2.4), {});
        d.joints[static_cast<std::size_t>(toes)].end_site = Vec3(0, 0, 1.0);
    }
    return skeleton_build(d, "synthetic").value();
}

// A gait: its stride (model steps), the femur's swing, and its posture: the trunk's forward lean,
// the knee's bend in stance and its flexion in swing, the elbows' bend, all growing with speed as
// in captured walks and runs.
struct GaitShape {
    const char* name;
    double period_steps, swing, lean, knee, knee_flexion, elbow;  // degrees but the period
};
// `frames` raw frames (120 fps, 3 per model step) of a gait, starting at `phase`: each joint a
// periodic waveform of the stride phase with its own harmonics and offsets, the legs and arms in
// antiphase. Like captured gaits, strides vary: cadence by about 5 % and amplitude by about 8 %
// from stride to stride, and every angle carries a little noise. (Perfect waveforms would let
// three steps of history give away the cadence, so that a model could learn to ignore its command.)
inline Motion synthetic_clip(const Skeleton& s, const GaitShape& g, int frames, double phase,
                             std::uint64_t seed) {
    Rng rng(seed);
    Motion m;
    m.fps = 120;
    m.values.setZero(s.channel_count(), frames);
    const auto set = [&](const std::string& label, int f, double v) {
        m.values(s.find_channel(label), f) = v + 0.3 * rng.normal();
    };
    double a = phase, rate = 1.0, k = 1.0;
    for (int f = 0; f < frames; ++f) {
        const double before = a;
        a += 2 * kPi * rate / (3 * g.period_steps);
        if (std::floor(a / (2 * kPi)) != std::floor(before / (2 * kPi))) {  // a new stride
            rate = 1.0 + 0.05 * rng.normal();
            k = 1.0 + 0.08 * rng.normal();
        }
        set("root.TY", f, 15.5 + 0.3 * std::sin(2 * a));
        set("root.RX", f, g.lean + 1.5 * std::sin(2 * a));
        set("root.RY", f, 4 * k * std::sin(a));
        set("root.RZ", f, 2 * k * std::sin(a + 0.7));
        set("lowerback.RX", f, 0.5 * g.lean + std::sin(2 * a + 0.3));
        set("lowerback.RY", f, -3 * k * std::sin(a));
        set("lowerback.RZ", f, std::sin(a + 1.2));
        set("lowerneck.RX", f, -0.3 * g.lean + 0.8 * std::sin(2 * a + 1));
        set("lowerneck.RZ", f, 0.5 * std::sin(a));
        for (const std::string side : {"l", "r"}) {
            const double p = side == "l" ? a : a + kPi;
            set(side + "femur.RX", f, k * g.swing * (std::sin(p) + 0.15 * std::sin(2 * p + 0.5)));
            set(side + "femur.RY", f, 2 * std::sin(p + 0.4));
            set(side + "femur.RZ", f, (side == "l" ? 1 : -1) * (3 + 2 * std::sin(2 * p)));
            set(side + "tibia.RX", f,
                g.knee + 0.5 * k * g.knee_flexion * (1 - std::cos(p + 1)) + 4 * std::sin(2 * p));
            set(side + "foot.RX", f,
                k * (0.4 * g.swing * std::sin(p - 1) + 0.2 * g.swing * std::sin(2 * p)));
            set(side + "foot.RZ", f, 3 * std::sin(p + 2));
            set(side + "humerus.RX", f, -0.8 * k * g.swing * std::sin(p + 0.2));
            set(side + "humerus.RZ", f, (side == "l" ? 1 : -1) * (8 + 0.2 * g.elbow));
            set(side + "radius.RX", f, g.elbow + 0.3 * k * g.swing * (1 + std::sin(p + 0.5)));
        }
    }
    return m;
}

// The five body parts of the reference model on the synthetic body.
inline std::vector<BodyPart> synthetic_parts() {
    return {{"trunk", {"root", "lowerback", "lowerneck"}},
            {"right_arm", {"rhumerus", "rradius"}},
            {"left_arm", {"lhumerus", "lradius"}},
            {"right_leg", {"rfemur", "rtibia", "rfoot"}},
            {"left_leg", {"lfemur", "ltibia", "lfoot"}}};
}

// The left hip's swing in `m` (degrees, end to end) on the synthetic body.
inline double hip_swing(const Skeleton& s, const Motion& m) {
    const auto row = m.values.row(s.find_channel("lfemur.RX"));
    return row.maxCoeff() - row.minCoeff();
}

}  // namespace tdbn::test
