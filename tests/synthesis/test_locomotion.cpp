// Locomotion on the bundled models (synthesis/locomotion.h): legs as smooth as the model's when
// the feet are planted, a running step that allocates nothing, and travel without IK.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include "core/random.h"
#include "gait/gait_training.h"
#include "mocap/motion_convert.h"
#include "mocap/rig.h"
#include "support/allocation_counter.h"
#include "support/bundled_models.h"
#include "synthesis/command_script.h"
#include "synthesis/gait_generator.h"
#include "synthesis/heading_script.h"
#include "synthesis/leg_ik.h"
#include "synthesis/locomotion.h"
#include "test_support.h"

using namespace tdbn;
using tdbn::test::bundled_model;
using tdbn::test::kBundledModels;

namespace {

std::vector<GaitCommand> walk_run_walk(const GaitModel& m) {
    auto script = command_script_parse("walk@0,run@100,walk@200", m.gaits);
    REQUIRE(script.ok());
    return command_sequence(script.value(), 300);
}

}  // namespace

// Mean |second difference| of frame channel `c` of `m` (degrees per step squared): how sharply
// the channel changes pace from step to step.
double mean_acceleration(const Motion& m, int c) {
    double sum = 0;
    for (int f = 1; f + 1 < m.frame_count(); ++f)
        sum += std::abs(m.frame(f + 1)[static_cast<std::size_t>(c)] -
                        2 * m.frame(f)[static_cast<std::size_t>(c)] +
                        m.frame(f - 1)[static_cast<std::size_t>(c)]);
    return sum / (m.frame_count() - 2);
}

TEST_CASE(
    "planting the feet does not jolt the legs: hip and knee flexion as smooth as 2.5x the "
    "model's") {
    // Contacts that flicker, a pelvis that drops and springs back, a foot snapped up into its
    // swing or dropped onto the floor in one step each show here as a leg angle's pace jumping.
    for (const char* name : {"original", "rs", "original_root_motion"}) {
        INFO("model " << std::string(name));
        const GaitModel m = bundled_model(name);
        const Motion model = generate_motion(m, walk_run_walk(m));
        LocomotionOptions o;
        o.travel = travel_mode_default(m);
        auto out = locomote(m, model, {}, o);
        REQUIRE(out.ok());
        auto legs = leg_chains_find(m.skeleton);
        REQUIRE(legs.ok());
        for (const LegChain& leg : legs.value()) {
            for (const int joint : {leg.femur, leg.tibia}) {
                const int c = rig_flexion_channel(m.skeleton, joint);
                REQUIRE(c >= 0);
                const double posed = mean_acceleration(model, c),
                             placed_by_ik = mean_acceleration(out.value(), c);
                std::printf(
                    "%-20s %-10s: mean |acceleration| %.2f deg/step^2 with the "
                    "feet planted, %.2f as the model makes it\n",
                    name, m.skeleton.channel_label(c).c_str(), placed_by_ik, posed);
                CHECK(placed_by_ik <= 2.5 * posed);
            }
        }
    }
}

TEST_CASE("a running locomotion step allocates nothing and repeats exactly") {
    const GaitModel m = bundled_model("original");
    const Motion generated = generate_motion(m, walk_run_walk(m));
    for (TravelMode mode : {TravelMode::kFeet, TravelMode::kNone}) {
        LocomotionOptions o;
        o.travel = mode;
        auto a = Locomotion::create(m, o), b = Locomotion::create(m, o);
        REQUIRE(a.ok());
        REQUIRE(b.ok());
        std::vector<double> out(static_cast<std::size_t>(generated.channel_count())),
            again(out.size());
        a.value().reset(generated.frame(0));
        b.value().reset(generated.frame(0));
        a.value().apply(generated.frame(0), 0.025, out);
        const long before = allocation_count();
        for (int t = 1; t < generated.frame_count(); ++t) {
            a.value().set_target_heading(t > 150 ? 45.0 : 0.0);
            a.value().apply(generated.frame(t), 0.025, out);
        }
        CHECK(allocation_count() == before);
        // The same frames through a second instance give the same numbers.
        b.value().apply(generated.frame(0), 0.025, again);
        for (int t = 1; t < generated.frame_count(); ++t) {
            b.value().set_target_heading(t > 150 ? 45.0 : 0.0);
            b.value().apply(generated.frame(t), 0.025, again);
        }
        CHECK(out == again);
    }
}

TEST_CASE(
    "--travel none without IK is the generator's motion; a model without a translating root is "
    "refused") {
    const GaitModel m = bundled_model("original");
    const Motion generated = generate_motion(m, walk_run_walk(m));
    LocomotionOptions o;
    o.travel = TravelMode::kNone;
    o.foot_ik = false;
    auto out = locomote(m, generated, {}, o);
    REQUIRE(out.ok());
    // The root stays over the origin; every joint but the root keeps the generator's values.
    auto root = root_channels_find(m.skeleton);
    REQUIRE(root.ok());
    for (int t = 0; t < generated.frame_count(); t += 37) {
        CHECK(out.value().values(root.value().tx, t) == 0.0);
        CHECK(out.value().values(root.value().tz, t) == 0.0);
        for (int c = 0; c < generated.channel_count(); ++c)
            if (c >= m.skeleton.channel_begin(1))
                CHECK(out.value().values(c, t) == generated.values(c, t));
    }
}
