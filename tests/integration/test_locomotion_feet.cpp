// Locomotion on the bundled models judged by the experiment's own definitions
// (metrics/foot_contact.h) against the captured data's figures measured the same way: travel,
// planted feet, steering, and long random runs.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include "core/random.h"
#include "gait/gait_training.h"
#include "metrics/foot_contact.h"
#include "mocap/motion_convert.h"
#include "mocap/rig.h"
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

// The model's motion under `commands`, placed on the ground by locomotion with the model's
// default travel and the feet planted, steering to `headings` (degrees per step).
Motion placed(const GaitModel& m, const std::vector<GaitCommand>& commands,
              const std::vector<double>& headings) {
    LocomotionOptions o;
    o.travel = travel_mode_default(m);
    auto out = locomote(m, generate_motion(m, commands), headings, o);
    REQUIRE_MESSAGE(out.ok(), (out.ok() ? "" : out.error().message));
    return std::move(out).value();
}

std::vector<GaitCommand> walk_run_walk(const GaitModel& m) {
    auto script = command_script_parse("walk@0,run@100,walk@200", m.gaits);
    REQUIRE(script.ok());
    return command_sequence(script.value(), 300);
}

// The captured training data's own figures, by the report's definitions.
struct DataFigures {
    double skating = 0, walk_speed = 0, run_speed = 0;
};

std::optional<DataFigures> data_figures() {
    auto dir = test::cmu_dir();
    if (!dir) return std::nullopt;
    auto set = training_set_load(*dir + "/35", GaitConfig{});
    REQUIRE(set.ok());
    DataFigures d;
    double frames = 0;
    int walks = 0, runs = 0;
    const Skeleton& s = set.value().skeleton;
    for (int i = 0; i < set.value().clips.size(); ++i) {
        // At the model's step rate, as the experiment measures the data.
        const Motion clip =
            motion_resample(s, set.value().clips.motions[static_cast<std::size_t>(i)], 40.0);
        d.skating += foot_skating(s, clip, false).speed * clip.frame_count();
        frames += clip.frame_count();
        const bool run = set.value().clips.gait[static_cast<std::size_t>(i)] == 1;
        (run ? d.run_speed : d.walk_speed) += ground_speed(s, clip, 0, clip.frame_count() - 1);
        ++(run ? runs : walks);
    }
    d.skating /= frames;
    d.walk_speed /= walks;
    d.run_speed /= runs;
    return d;
}

}  // namespace

TEST_CASE(
    "every bundled model walks, runs and walks on the ground: no more skating than the data, toes "
    "on the floor") {
    const auto data = data_figures();
    if (!data) return;
    std::printf("data: toe speed in contact %.3f m/s, walking %.2f m/s, running %.2f m/s\n",
                data->skating, data->walk_speed, data->run_speed);
    for (const char* name : kBundledModels) {
        INFO("model " << std::string(name));
        const GaitModel m = bundled_model(name);
        const Motion motion = placed(m, walk_run_walk(m), {});
        const FootSkating f = foot_skating(m.skeleton, motion, false);
        const double walk = 0.5 * (ground_speed(m.skeleton, motion, 50, 100) +
                                   ground_speed(m.skeleton, motion, 250, 299));
        const double run = ground_speed(m.skeleton, motion, 150, 200);
        std::printf(
            "%-20s travel %-5s: toe speed in contact %.3f m/s, toe above the floor median %.1f cm, "
            "highest %.1f cm, lowest %.1f cm; "
            "walking %.2f m/s, running %.2f m/s\n",
            name, travel_mode_name(travel_mode_default(m)), f.speed, 100 * f.toe_median,
            100 * f.toe_highest, 100 * f.toe_lowest, walk, run);
        CHECK(f.speed <= data->skating);
        CHECK(f.contact_fraction > 0.2);  // the feet do touch the floor
        // The toe joint in contact (foot_skating reports it less kToeClearance): the whole foot
        // lies on the floor (test_foot_floor.cpp), so it stands between the floor and 3 cm above.
        CHECK(f.toe_median >= -kToeClearance);
        CHECK(f.toe_median <= 0.0);
        CHECK(f.toe_highest <= 0.03);
        CHECK(f.toe_lowest >= -kToeClearance - 0.001);
        if (m.layout.has_root_motion()) {
            CHECK(std::abs(walk / data->walk_speed - 1) <= 0.15);
            CHECK(std::abs(run / data->run_speed - 1) <= 0.15);
        } else {
            // The in-place models walk at 1.11 m/s (the data: 1.25), carried by the planted foot
            // that moves back fastest (0.83-0.89 averaged with a landing heel's).
            CHECK(std::abs(walk / data->walk_speed - 1) <= 0.20);
            CHECK(run > walk);
        }
    }
}

TEST_CASE(
    "a scripted 90-degree turn: the travel direction turns by 90 +- 5 degrees, the feet stay "
    "planted") {
    const auto data = data_figures();
    if (!data) return;
    for (const char* name : {"original", "original_root_motion"}) {
        INFO("model " << std::string(name));
        const GaitModel m = bundled_model(name);
        auto headings = heading_script_parse("0@0,90@150");
        REQUIRE(headings.ok());
        const Motion motion = placed(m, std::vector<GaitCommand>(400, GaitCommand::single(0)),
                                     heading_sequence(headings.value(), 400));
        const double first = ground_direction(m.skeleton, motion, 0, 49),
                     last = ground_direction(m.skeleton, motion, 350, 399);
        const double turned = std::remainder(last - first, 360.0);
        const FootSkating f = foot_skating(m.skeleton, motion, false);
        std::printf("%-20s turn: travel direction turned %.1f deg, toe speed in contact %.3f m/s\n",
                    name, turned, f.speed);
        CHECK(std::abs(turned - 90) <= 5);
        CHECK(f.speed <= data->skating);
    }
}

TEST_CASE(
    "10,000 steps of random commands and turns: on the floor, travelling, the gait neither dying "
    "out nor exploding") {
    const GaitModel m = bundled_model("original");
    Rng rng(7);
    std::vector<GaitCommand> commands(10000);
    std::vector<double> headings(10000);
    double heading = 0;
    GaitCommand command = GaitCommand::single(0);
    for (int t = 0; t < 10000; ++t) {
        if (t % 120 == 0) {
            command = GaitCommand::single(rng.uniform() < 0.5 ? 0 : 1);
            heading += 360 * (rng.uniform() - 0.5);
        }
        commands[static_cast<std::size_t>(t)] = command;
        headings[static_cast<std::size_t>(t)] = heading;
    }
    const Motion motion = placed(m, commands, headings);
    REQUIRE(motion.values.allFinite());
    auto root = root_channels_find(m.skeleton);
    REQUIRE(root.ok());
    const double unit = m.skeleton.metres_per_unit();
    double lowest_root = 1e9, highest_root = -1e9, slowest = 1e9, fastest = 0;
    for (int t = 0; t < motion.frame_count(); ++t) {
        const double y = motion.values(root.value().ty, t) * unit;
        lowest_root = std::min(lowest_root, y);
        highest_root = std::max(highest_root, y);
    }
    for (int t = 200; t + 100 <= motion.frame_count(); t += 100) {
        const double v = ground_speed(m.skeleton, motion, t, t + 99);
        slowest = std::min(slowest, v);
        fastest = std::max(fastest, v);
    }
    const FootSkating f = foot_skating(m.skeleton, motion, false);
    std::printf(
        "10,000 steps: root height %.2f .. %.2f m, speed over 100 steps %.2f .. %.2f m/s, toe "
        "lowest %.1f cm, skating %.3f m/s\n",
        lowest_root, highest_root, slowest, fastest, 100 * f.toe_lowest, f.speed);
    CHECK(lowest_root > 0.7);   // the pelvis stays at standing height: no collapse
    CHECK(highest_root < 1.2);  // and the body does not float up
    CHECK(slowest > 0.3);       // it keeps going (the gait does not die out)
    CHECK(fastest < 5.0);       // nor explode
    CHECK(f.toe_lowest >= -kToeClearance - 0.001);  // no toe joint under the floor
    CHECK(f.contact_fraction > 0.2);
}
