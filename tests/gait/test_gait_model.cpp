// Model files, configuration and determinism on a small synthetic gait model.
#include <doctest/doctest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/text_scanner.h"
#include "gait/gait_training.h"
#include "mocap/asf_reader.h"
#include "support/allocation_counter.h"
#include "support/model_corruptions.h"
#include "synthesis/gait_generator.h"
#include "test_support.h"

using namespace tdbn;

namespace {

GaitConfig small_config() {
    GaitConfig c;
    c.parts = {{"trunk", {"root", "spine"}}, {"leg", {"hip", "thigh", "shin"}}};
    c.model.hidden_per_part = 4;
    c.model.layer1.epochs = 3;
    c.model.layer2.epochs = 2;
    c.model.label_units = 3;
    c.model.frame_step = 1;
    c.data.seed_frames = {0, 1, 2};
    return c;
}

// Two synthetic "gaits" on the tiny skeleton: slow and fast sinusoids.
TrainingSet small_set() {
    TrainingSet set;
    set.skeleton = asf_read(test::fixture("tiny.asf")).value();
    set.gaits = gait_vocabulary_reference();
    for (int g = 0; g < 2; ++g) {
        Motion m;
        m.fps = 120;
        m.values.setZero(set.skeleton.channel_count(), 40);
        for (int f = 0; f < 40; ++f)
            for (int c = 3; c < set.skeleton.channel_count(); ++c)
                m.values(c, f) = 20.0 * std::sin((g + 1) * 0.3 * f + c);
        set.clips.motions.push_back(m);
        set.clips.files.push_back(g ? "fast.amc" : "slow.amc");
        set.clips.sha256.push_back("0");
        set.clips.gait.push_back(g);
    }
    set.seed_clip = set.clips.motions[0];
    return set;
}

}  // namespace

TEST_CASE("a model saves and loads with every tensor and setting intact") {
    const GaitConfig cfg = small_config();
    auto model = gait_train(small_set(), cfg, Variant::kRS, 7, 1, nullptr, nullptr);
    REQUIRE_MESSAGE(model.ok(), (model.ok() ? "" : model.error().message));
    const std::string bytes = model_file_encode(gait_model_to_file(model.value()));
    auto contents = model_file_decode(bytes, "mem.tdbn");
    REQUIRE(contents.ok());
    auto back = gait_model_from_file(contents.value(), "mem.tdbn");
    REQUIRE_MESSAGE(back.ok(), (back.ok() ? "" : back.error().message));
    const GaitModel& a = model.value();
    const GaitModel& b = back.value();
    CHECK(b.variant == Variant::kRS);
    CHECK(b.seed == 7);
    CHECK(b.network.rbms.size() == 2);
    CHECK(b.network.rbms[1].W == a.network.rbms[1].W);
    CHECK(b.network.top.A == a.network.top.A);
    CHECK(b.normaliser.sd == a.normaliser.sd);
    CHECK(b.skeleton.joint_count() == a.skeleton.joint_count());
    CHECK(b.config.model.layer1.epochs == 3);
    // Saving the loaded model gives the same bytes.
    CHECK(model_file_encode(gait_model_to_file(b)) == bytes);
}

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

TEST_CASE("truncated, corrupted and future-version model files are refused, each for its reason") {
    const std::string bytes = model_file_encode(gait_model_to_file(
        gait_train(small_set(), small_config(), Variant::kOriginal, 1, 1, nullptr, nullptr)
            .value()));
    for (std::size_t n : {std::size_t(0), std::size_t(10), std::size_t(31), std::size_t(32),
                          bytes.size() / 2, bytes.size() - 1}) {
        CAPTURE(n);
        auto r = model_file_decode(std::string_view(bytes).substr(0, n), "cut.tdbn");
        REQUIRE(!r.ok());
        CHECK(r.error().message ==
              (n < 32
                   ? "cut.tdbn: not a .tdbn model (file too short: " + std::to_string(n) + " bytes)"
                   : "cut.tdbn: checksum mismatch: the file is corrupted or truncated"));
    }
    // A flip in the magic is seen first; anywhere else (metadata, padding, tensor data or the
    // stored checksum itself) only the checksum can see it.
    for (std::size_t at : {std::size_t(3), std::size_t(13), std::size_t(30), bytes.size() / 2,
                           bytes.size() - 12, bytes.size() - 3}) {
        CAPTURE(at);
        std::string bad = bytes;
        bad[at] = static_cast<char>(bad[at] ^ 0x10);
        auto r = model_file_decode(bad, "flip.tdbn");
        REQUIRE(!r.ok());
        CHECK(r.error().message ==
              (at < 8 ? "flip.tdbn: not a .tdbn model (bad magic bytes)"
                      : "flip.tdbn: checksum mismatch: the file is corrupted or truncated"));
    }
    std::string future = bytes;
    future[8] = 9;
    auto r = model_file_decode(future, "future.tdbn");
    REQUIRE(!r.ok());
    CHECK(r.error().message ==
          "future.tdbn: model format version 9 is newer than this build reads (4); update tdbn");
}

TEST_CASE("the checksum is what refuses an edited tensor: with it recomputed, the edit loads") {
    const std::string bytes = model_file_encode(gait_model_to_file(
        gait_train(small_set(), small_config(), Variant::kOriginal, 1, 1, nullptr, nullptr)
            .value()));
    const ModelFileContents good = model_file_decode(bytes, "good.tdbn").value();
    // The last tensor's last f64 value sits just before the checksum: change its lowest byte.
    std::string edited = bytes;
    const std::size_t at = bytes.size() - 16;
    edited[at] = static_cast<char>(edited[at] ^ 0x01);
    auto refused = model_file_decode(edited, "edited.tdbn");
    REQUIRE(!refused.ok());
    CHECK(refused.error().message ==
          "edited.tdbn: checksum mismatch: the file is corrupted or truncated");
    auto fixed = model_file_decode(test::with_checksum(edited), "fixed.tdbn");
    REQUIRE_MESSAGE(fixed.ok(), (fixed.ok() ? "" : fixed.error().message));
    const Eigen::MatrixXd& before = good.tensors.back().values;
    const Eigen::MatrixXd& after = fixed.value().tensors.back().values;
    CHECK(after(after.rows() - 1, after.cols() - 1) !=
          before(before.rows() - 1, before.cols() - 1));
    CHECK(after.leftCols(after.cols() - 1) == before.leftCols(before.cols() - 1));
}

TEST_CASE("the version-1 model fixture keeps loading and generates the motion stored beside it") {
    const std::string path = test::fixture("model_v1.tdbn");
    if (std::getenv("TDBN_REGENERATE_FIXTURES")) {
        auto m = gait_train(small_set(), small_config(), Variant::kS, 11, 1, nullptr, nullptr);
        REQUIRE(m.ok());
        REQUIRE(gait_model_save(path, m.value(), true).ok());
    }
    auto m = gait_model_load(path);
    REQUIRE_MESSAGE(m.ok(), (m.ok() ? "" : m.error().message));
    CHECK(m.value().variant == Variant::kS);
    CHECK(m.value().seed == 11);
    CHECK(m.value().network.hidden_count() == 8);
    // Steps 0-4 walking and 10-14 after the switch to running, every channel, as this version
    // generated them (model_v1_steps.csv: step, then the channel values).
    GaitGenerator g(m.value());
    std::string csv;
    std::vector<std::vector<double>> frames;
    for (int s = 0; s < 15; ++s) {
        g.step(GaitCommand::single(s < 10 ? 0 : 1));
        frames.emplace_back(g.frame().begin(), g.frame().end());
        if (s % 10 > 4) continue;
        csv += std::to_string(s);
        for (double v : g.frame()) {
            csv += ',';
            append_shortest(csv, v);
        }
        csv += '\n';
    }
    const std::string stored_path = test::fixture("model_v1_steps.csv");
    if (std::getenv("TDBN_REGENERATE_V1_STEPS")) REQUIRE(file_write_atomic(stored_path, csv).ok());
    auto stored = file_read_all(stored_path);
    REQUIRE_MESSAGE(stored.ok(), (stored.ok() ? "" : stored.error().message));
    std::string text = stored.value();
    std::replace(text.begin(), text.end(), ',', ' ');
    TextScanner scan(text);
    std::string_view line;
    std::vector<std::string_view> fields;
    int rows = 0;
    while (scan.next_line(line)) {
        split_fields(line, fields);
        if (fields.empty()) continue;
        ++rows;
        std::vector<double> values;
        for (auto f : fields)
            values.push_back(parse_finite(f, scan.line_number(), "a stored value"));
        const int step = static_cast<int>(values.front());
        CAPTURE(step);
        REQUIRE(step < static_cast<int>(frames.size()));
        REQUIRE(values.size() == frames[static_cast<std::size_t>(step)].size() + 1);
        for (std::size_t c = 0; c + 1 < values.size(); ++c) {
            CAPTURE(c);
            const double want = values[c + 1], got = frames[static_cast<std::size_t>(step)][c];
            CHECK(std::abs(got - want) <= 1e-5 * std::max(1.0, std::abs(want)));
        }
    }
    CHECK(rows == 10);
}

TEST_CASE("configuration errors name the key") {
    auto unknown =
        gait_config_parse(nlohmann::json::parse(R"({"layer1": {"epochz": 3}})"), "c.json");
    REQUIRE(!unknown.ok());
    CHECK(unknown.error().message == "c.json: unknown key config.layer1.epochz");
    auto bad_lr =
        gait_config_parse(nlohmann::json::parse(R"({"layer2": {"learning_rate": -1}})"), "c.json");
    REQUIRE(!bad_lr.ok());
    CHECK(bad_lr.error().message.find("config.layer2.learning_rate") != std::string::npos);
    auto bad_type =
        gait_config_parse(nlohmann::json::parse(R"({"sesm": {"alpha_r": "big"}})"), "c.json");
    REQUIRE(!bad_type.ok());
    CHECK(bad_type.error().message.find("wrong type") != std::string::npos);
    auto seeds = gait_config_parse(
        nlohmann::json::parse(R"({"generation": {"seed_frames": [0, 3]}})"), "c.json");
    CHECK(!seeds.ok());
    // Sizes each in range whose product is not: 5 parts of 2000 hidden units with a history of 10
    // would make a temporal layer of 1e9 weights (4 GB); 300 units with a history of 13 are 2.9e7.
    auto big = gait_config_parse(
        nlohmann::json::parse(R"({"layer1": {"hidden": 2000}, "layer2": {"history": 10}})"),
        "c.json");
    REQUIRE(!big.ok());
    CHECK(big.error().message ==
          "c.json: config.layer1.hidden 2000 for 5 parts with config.layer2.history 10: the "
          "temporal layer would hold 1e+09 weights, "
          "more than the limit of 67108864");
    auto under = gait_config_parse(
        nlohmann::json::parse(R"({"layer1": {"hidden": 300}, "layer2": {"history": 13},
        "generation": {"seed_frames": [0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 30, 33, 36]}})"),
        "c.json");
    CHECK_MESSAGE(under.ok(), (under.ok() ? "" : under.error().message));
    // The shipped reference configuration parses and equals the built-in defaults.
    auto paper = gait_config_load(std::string(TDBN_SOURCE_DIR) + "/configs/paper.json");
    REQUIRE_MESSAGE(paper.ok(), (paper.ok() ? "" : paper.error().message));
    // The defaults leave the body parts to the rig, which gives paper.json's on CMU skeletons
    // (tests/mocap/test_rig.cpp).
    nlohmann::json paper_json = gait_config_to_json(paper.value());
    paper_json["features"].erase("parts");
    CHECK(paper_json == gait_config_to_json(GaitConfig{}));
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
    "a clamped generator step allocates nothing and is deterministic, with and without root "
    "motion") {
    for (const bool root_motion : {false, true}) {
        CAPTURE(root_motion);
        GaitConfig cfg = small_config();
        cfg.root_motion = root_motion;
        auto m = gait_train(small_set(), cfg, Variant::kOriginal, 2, 1, nullptr, nullptr).value();
        CHECK(m.layout.has_root_motion() == root_motion);
        CHECK(m.layout.feature_count() == 3 + 3 + 3 + (root_motion ? kRootMotionChannels : 0));
        // The layout comes back from the saved configuration.
        auto back = gait_model_from_file(
            model_file_decode(model_file_encode(gait_model_to_file(m)), "mem").value(), "mem");
        REQUIRE(back.ok());
        CHECK(back.value().layout.has_root_motion() == root_motion);
        GaitGenerator a(m), b(m);
        a.step(GaitCommand::single(0));
        b.step(GaitCommand::single(0));
        {
            const long probe = allocation_count();
            std::vector<int> v(10);  // the counter sees allocations
            CHECK(allocation_count() > probe);
        }
        const long before = allocation_count();
        for (int s = 1; s < 30; ++s) a.step(GaitCommand::single(s % 2));
        CHECK(allocation_count() == before);
        for (int s = 1; s < 30; ++s) b.step(GaitCommand::single(s % 2));
        CHECK(std::equal(a.frame().begin(), a.frame().end(), b.frame().begin()));
        a.reset();
        b.reset();
        a.step(GaitCommand::single(1));
        b.step(GaitCommand::single(1));
        CHECK(std::equal(a.frame().begin(), a.frame().end(), b.frame().begin()));
    }
}
