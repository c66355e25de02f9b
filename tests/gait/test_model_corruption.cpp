// The bundled model, corrupted every way of model_corruptions.h: each is refused at the stage
// and for the reason given there, with the file named; and the untouched file loads and runs.
#include <doctest/doctest.h>

#include "core/text_scanner.h"
#include "gait/gait_model.h"
#include "mocap/motion_convert.h"
#include "support/model_corruptions.h"
#include "synthesis/gait_generator.h"

using namespace tdbn;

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
