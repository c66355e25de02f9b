// Model files (gait/gait_model.h): saved and loaded intact, refused when truncated, corrupted or
// of a future version, the checksum, the version-1 fixture; the bundled model corrupted every way
// of model_corruptions.h, each refused at the stage and for the reason given there; and the
// bundled model of gaits and styles against the configuration that trains it.
#include <doctest/doctest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/sha256.h"
#include "core/text_scanner.h"
#include "gait/gait_model.h"
#include "gait/gait_training.h"
#include "mocap/motion_convert.h"
#include "support/model_corruptions.h"
#include "support/small_model.h"
#include "synthesis/gait_generator.h"
#include "test_support.h"

using namespace tdbn;
using tdbn::test::small_config;
using tdbn::test::small_set;

namespace {

std::string bundled() {
    return file_read_all(std::string(TDBN_SOURCE_DIR) + "/assets/models/original.tdbn").value();
}

// The error of reading `bytes` as a model, or "" when it loads.
std::string load_error(const std::string& bytes, const std::string& source,
                       Result<GaitModel>* model = nullptr) {
    auto contents = model_file_decode(bytes, source);
    if (!contents) return contents.error().message;
    auto m = gait_model_from_file(contents.value(), source);
    if (!m) return m.error().message;
    if (model) *model = std::move(m);
    return "";
}

void check_refused(const test::Corruption& c) {
    CAPTURE(c.name);
    const std::string source = c.name + ".tdbn";
    Result<GaitModel> model = Error{""};
    const std::string error = load_error(c.bytes, source, &model);
    if (c.stage == "load") {
        REQUIRE_MESSAGE(!error.empty(), "a corrupted model loaded");
        CHECK(error.rfind(source + ": ", 0) == 0);
        CHECK_MESSAGE(error.find(c.reason) != std::string::npos,
                      error << " does not say " << c.reason);
        return;
    }
    REQUIRE_MESSAGE(error.empty(), error);
    const Motion motion =
        generate_motion(model.value(), std::vector<GaitCommand>(5, GaitCommand::single(0)));
    if (c.stage == "generate") {
        CHECK(!motion.values.allFinite());
        return;
    }
    REQUIRE(motion.values.allFinite());
    auto bvh = bvh_from_acclaim(model.value().skeleton, motion, 0.01);
    REQUIRE(!bvh.ok());
    CHECK_MESSAGE(bvh.error().message.find(c.reason) != std::string::npos, bvh.error().message);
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

TEST_CASE("the untouched bundled model loads and generates finite motion") {
    Result<GaitModel> model = Error{""};
    REQUIRE(load_error(bundled(), "original.tdbn", &model).empty());
    const Motion motion =
        generate_motion(model.value(), std::vector<GaitCommand>(40, GaitCommand::single(1)));
    CHECK(motion.values.allFinite());
    CHECK(bvh_from_acclaim(model.value().skeleton, motion, 0.01).ok());
}

TEST_CASE("every truncation of a model file at a stride is refused, for its reason") {
    const auto cuts = test::model_truncations(bundled(), 997);
    CHECK(cuts.size() > 300);
    for (const auto& c : cuts) check_refused(c);
}

TEST_CASE("seeded bit flips are refused by the checksum, or by the magic and version before it") {
    const auto flips = test::model_bit_flips(bundled(), 400, 20240614);
    int by_checksum = 0;
    for (const auto& c : flips) {
        check_refused(c);
        by_checksum += c.reason.rfind("checksum", 0) == 0;
    }
    CHECK(by_checksum > 250);  // most flips land past the header: only the checksum can see them
}

TEST_CASE(
    "metadata, header and tensor edits with the checksum recomputed are refused, naming the "
    "value") {
    const auto edits = test::model_edits(bundled());
    CHECK(edits.size() >= 30);
    for (const auto& c : edits) check_refused(c);
}

TEST_CASE("the bundled model of gaits and styles is the one configs/bandai-styles.json trains") {
    auto loaded =
        gait_model_load(std::string(TDBN_SOURCE_DIR) + "/assets/models/bandai_styles.tdbn");
    REQUIRE_MESSAGE(loaded.ok(), (loaded.ok() ? "" : loaded.error().message));
    const GaitModel& m = loaded.value();
    CHECK(m.gaits.names == std::vector<std::string>{"walk", "run"});
    CHECK(m.styles.names == std::vector<std::string>{"normal", "active", "exhausted", "youthful"});
    CHECK(m.seed == 1);
    CHECK(m.provenance.at("threads") == 2);
    // Its configuration is the repository's, key for key.
    auto config = gait_config_load(std::string(TDBN_SOURCE_DIR) + "/configs/bandai-styles.json");
    REQUIRE(config.ok());
    CHECK(gait_config_to_json(m.config)["layer1"] == gait_config_to_json(config.value())["layer1"]);
    CHECK(gait_config_to_json(m.config)["layer2"] == gait_config_to_json(config.value())["layer2"]);
    CHECK(m.config.data.labels == config.value().data.labels);
    CHECK(m.config.turn_input);
    // Trained on the data as it is: every file it names has the bytes it recorded (when the data
    // is here), and none of the held-out clips is among them.
    const nlohmann::json& files = m.provenance.at("training_files");
    CHECK(files.size() == 574);
    const char* env = std::getenv("TDBN_BANDAI_DIR");
    const std::string dir = std::string(env ? env : TDBN_BANDAI_DIR_DEFAULT) + "/dataset-2";
    if (!std::filesystem::exists(dir + "/dataset-2_walk_normal_001.bvh")) return;
    for (const nlohmann::json& f : files) {
        const std::string name = f.at("file").get<std::string>();
        std::ifstream in(dir + "/" + name, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), {});
        CAPTURE(name);
        CHECK(sha256_hex(bytes) == f.at("sha256").get<std::string>());
        for (const GaitClips& g : config.value().data.gaits)
            CHECK(std::find(g.held_out.begin(), g.held_out.end(), name) == g.held_out.end());
    }
}
