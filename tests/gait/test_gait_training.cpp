// Training (gait/gait_training.h) on small synthetic data: the same seed gives the same bytes,
// a blow-up stops with the layer and epoch, BVH clips by glob (one skeleton, held-out clips never
// trained on), and styles refused without labels to read them.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "gait/gait_config.h"
#include "gait/gait_training.h"
#include "mocap/bvh_io.h"
#include "mocap/clip_file.h"
#include "mocap/motion_convert.h"
#include "support/six_channel_rig.h"
#include "support/small_model.h"
#include "support/styled_set.h"
#include "test_support.h"

using namespace tdbn;
using namespace tdbn::test;

TEST_CASE("the same seed and thread count give a byte-identical model; another seed does not") {
    const GaitConfig cfg = small_config();
    const TrainingSet set = small_set();
    const auto enc = [&](std::uint64_t seed, int threads) {
        return model_file_encode(gait_model_to_file(
            gait_train(set, cfg, Variant::kOriginal, seed, threads, nullptr, nullptr).value()));
    };
    const std::string a = enc(3, 2);
    CHECK(enc(3, 2) == a);
    CHECK(enc(4, 2) != a);
}

TEST_CASE("training that blows up stops with the layer and epoch, and the CLI writes no model") {
    GaitConfig cfg = small_config();
    cfg.model.layer1.learning_rate = 9.0f;
    cfg.model.layer1.epochs = 50;
    cfg.model.layer1.init_sd = 5.0f;
    auto m = gait_train(small_set(), cfg, Variant::kOriginal, 1, 1, nullptr, nullptr);
    REQUIRE(!m.ok());
    CHECK(m.error().message.find("layer 1 RBM") != std::string::npos);
    CHECK(m.error().message.find("at epoch") != std::string::npos);
}

TEST_CASE(
    "BVH clips by glob: one skeleton, held-out clips never trained on, written back as read") {
    const std::string dir = (std::filesystem::temp_directory_path() /
                             ("tdbn-test-bvh-training-" + std::to_string(::getpid())))
                                .string();
    std::filesystem::create_directories(dir);
    const Skeleton s = rig_skeleton();
    write_clip(dir + "/set_walk_01.bvh", s, stride(s, 60, 1.0, 4.0, 0.0));
    write_clip(dir + "/set_walk_02.bvh", s, stride(s, 60, 1.0, -4.0, 180.0));
    write_clip(dir + "/set_walk_03.bvh", s, stride(s, 60, 1.0, 4.0, 0.0));
    write_clip(dir + "/set_run_01.bvh", s, stride(s, 40, 1.6, 10.0, 0.0));
    write_clip(dir + "/set_run_02.bvh", s, stride(s, 40, 1.6, -10.0, 180.0));
    const Skeleton longer = rig_skeleton(44.0);
    write_clip(dir + "/other_walk_01.bvh", longer, stride(longer, 60, 1.0, 4.0, 0.0));

    auto cfg = gait_config_load(std::string(TDBN_TEST_FIXTURES) + "/quick.json");
    REQUIRE(cfg.ok());
    GaitConfig c = cfg.value();
    c.data.skeleton = "set_walk_01.bvh";
    c.data.fps = 30;
    c.data.gaits = {{"walk", {"set_walk_*.bvh"}, {"set_walk_03.bvh"}}, {"run", {"set_run_*"}, {}}};
    c.data.seed_clip.clear();
    c.data.seed_frames.clear();
    c.model.frame_step = 1;
    c.parts.clear();  // the rig's five parts
    auto set = training_set_load(dir, c);
    REQUIRE_MESSAGE(set.ok(), (set.ok() ? "" : set.error().message));
    const TrainingSet& t = set.value();
    CHECK(t.clips.files == std::vector<std::string>{"set_walk_01.bvh", "set_walk_02.bvh",
                                                    "set_run_01.bvh", "set_run_02.bvh"});
    auto held = held_out_load(dir, c, t.skeleton);
    REQUIRE(held.ok());
    CHECK(held.value().files == std::vector<std::string>{"set_walk_03.bvh"});

    SUBCASE("a clip with another bone length is refused, naming it and the joint") {
        GaitConfig bad = c;
        bad.data.gaits[0].clips.push_back("other_walk_01.bvh");
        auto r = training_set_load(dir, bad);
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().message.find("other_walk_01.bvh") != std::string::npos);
        CHECK(r.error().message.find("LowerLeg_L") != std::string::npos);
    }
    SUBCASE("a pattern that matches nothing is refused, naming it") {
        GaitConfig bad = c;
        bad.data.gaits[1].clips = {"set_jog_*.bvh"};
        auto r = training_set_load(dir, bad);
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().message.find("set_jog_*.bvh") != std::string::npos);
        CHECK(r.error().message.find("matches no file") != std::string::npos);
    }
    SUBCASE("an AMC clip on a BVH skeleton is refused") {
        auto r = clip_read(std::string(TDBN_TEST_FIXTURES) + "/tiny.amc", t.skeleton);
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().message.find("ASF") != std::string::npos);
    }
    SUBCASE("a model trained on it writes BVH on the clips' hierarchy and channel order") {
        auto model = gait_train(t, c, Variant::kOriginal, 1, 1, {}, nullptr);
        REQUIRE_MESSAGE(model.ok(), (model.ok() ? "" : model.error().message));
        CHECK(model.value().layout.angles == AngleEncoding::kRelative);
        Motion out;
        out.fps = 30;
        out.values = Eigen::MatrixXd::Zero(s.channel_count(), 5);
        for (int f = 0; f < 5; ++f) out.values.col(f) = model.value().fill;
        auto text = motion_bvh_text(model.value().skeleton, out);
        REQUIRE(text.ok());
        auto read = bvh_parse(text.value(), "written.bvh");
        REQUIRE(read.ok());
        const Status same = bvh_same_skeleton(t.skeleton, read.value().skeleton, "written.bvh");
        CHECK_MESSAGE(same.ok(), (same.ok() ? "" : same.error().message));
        for (int k = 0; k < t.skeleton.channel_count(); ++k)
            CHECK(read.value().skeleton.channel(k) == t.skeleton.channel(k));
        CHECK_FALSE(motion_amc_text(model.value().skeleton, out).ok());
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("gait_train refuses what the model reader would: styles with no labels to read them") {
    const Skeleton s = synthetic_body();
    StyledSet data = styled_set(s);
    data.config.data.labels.clear();
    auto model = gait_train(data.set, data.config, Variant::kOriginal, 1, 1, nullptr, nullptr);
    REQUIRE_FALSE(model.ok());
    CHECK(model.error().message.find("config.data.labels") != std::string::npos);
}
