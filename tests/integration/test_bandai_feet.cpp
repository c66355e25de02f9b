// Feet on the floor on another rig (issue 23): a model trained on the Bandai Namco walk and run
// (configs/bandai.json, BVH clips by glob) through walk-run-walk, measured on the BVH that
// `tdbn generate --out x.bvh` writes, against its own training clips measured the same way:
// toe tips never under the floor, ankles no more than 1 cm below the data's lowest stance ankle,
// toes in contact sliding no faster than the data's. The capture's floor is where its lowest toe
// tip is (4 cm above its origin in these files), the generated motion's at 0: heights are compared
// above each one's floor.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>

#include "gait/gait_training.h"
#include "metrics/foot_contact.h"
#include "support/foot_floor.h"
#include "test_support.h"

using namespace tdbn;

TEST_CASE("feet on the floor: a Bandai Namco model, on the data's own rig") {
    const std::string dir = std::string(TDBN_BANDAI_DIR_DEFAULT) + "/dataset-2";
    if (!std::filesystem::exists(dir + "/dataset-2_walk_normal_001.bvh")) {
        REQUIRE_MESSAGE(!test::data_required(), "Bandai data not found in " << dir);
        MESSAGE("Bandai data not found; skipped");
        return;
    }
    auto cfg = gait_config_load(std::string(TDBN_SOURCE_DIR) + "/configs/bandai.json");
    REQUIRE(cfg.ok());
    auto set = training_set_load(dir, cfg.value());
    REQUIRE_MESSAGE(set.ok(), (set.ok() ? "" : set.error().message));
    const Skeleton& s = set.value().skeleton;
    test::FootHeights data;
    double skating = 0, frames = 0;
    for (const Motion& clip : set.value().clips.motions) {
        test::foot_heights_add(s, clip, data);
        skating += foot_skating(s, clip, false).speed * clip.frame_count();
        frames += clip.frame_count();
    }
    skating /= frames;
    auto model = gait_train(set.value(), cfg.value(), Variant::kOriginal, 1, 2, {}, nullptr);
    REQUIRE_MESSAGE(model.ok(), (model.ok() ? "" : model.error().message));
    const BvhData bvh = test::generated_bvh(model.value(), "bandai");
    test::FootHeights h;
    test::foot_heights_add(bvh.skeleton, bvh.motion, h);
    const FootSkating f = foot_skating(bvh.skeleton, bvh.motion, false);
    std::printf(
        "data (%d clips): lowest ankle in stance %.1f cm, toe tip (its floor) %.1f cm, toe speed "
        "in contact "
        "%.3f m/s\nmodel: lowest ankle %.1f cm, toe joint %.1f cm, toe tip %.1f cm, toe speed in "
        "contact %.3f m/s\n",
        set.value().clips.size(), 100 * data.ankle_stance, 100 * data.tip, skating, 100 * h.ankle,
        100 * h.toe, 100 * h.tip, f.speed);
    CHECK(h.tip >= -0.005);
    CHECK(h.toe >= -0.005);
    const double data_floor = data.tip;
    CHECK(h.ankle >= data.ankle_stance - data_floor - 0.01);
    CHECK(f.speed <= skating);
}
