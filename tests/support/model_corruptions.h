#pragma once
// Corrupted versions of a gait model file, each with the reason a reader must give: truncations
// at a stride, seeded bit flips (caught by the checksum, or by the magic and version before it),
// and edits with the checksum recomputed: header flags, every metadata setting the generator
// sizes memory or divides by, non-finite tensors, parameters that overflow, skeleton offsets
// that overflow once converted to BVH units. Shared by test_model_corruption.cpp and the
// corruption sweep through the command line and the viewer (corrupt_models.cpp).

#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/sha256.h"
#include "models/model_file.h"

namespace tdbn::test {

struct Corruption {
    std::string name;  // file-name friendly: cut_01234, flip_000042_3, meta_fps_0, ...
    std::string bytes;
    std::string reason;  // part of the message a reader must give
    // Where the refusal comes: "load" (reading the model), "generate" (its motion is not finite),
    // "bvh" (the motion converted to BVH is not finite).
    std::string stage = "load";
    std::string field;  // what was edited: the metadata key, "header", a tensor, "cut" or "flip"
};

inline std::uint32_t u32_at(const std::string& b, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i)
        v = v << 8 | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
    return v;
}

// Rewrites the last 8 bytes with the checksum of everything before them.
inline std::string with_checksum(std::string b) {
    const std::uint64_t sum = fnv1a64(std::string_view(b).substr(0, b.size() - 8));
    for (int i = 0; i < 8; ++i)
        b[b.size() - 8 + static_cast<std::size_t>(i)] = static_cast<char>((sum >> (8 * i)) & 0xff);
    return b;
}

// Cuts at 0, `stride`, 2 `stride`, ..., and inside the header and the checksum.
inline std::vector<Corruption> model_truncations(const std::string& bytes, std::size_t stride) {
    std::vector<std::size_t> lengths{
        1, 7, 8, 12, 16, 23, 24, 31, 32, 33, bytes.size() - 8, bytes.size() - 1};
    for (std::size_t n = 0; n < bytes.size(); n += stride) lengths.push_back(n);
    std::vector<Corruption> out;
    for (std::size_t n : lengths) {
        char name[32];
        std::snprintf(name, sizeof name, "cut_%07zu", n);
        out.push_back({name, bytes.substr(0, n),
                       n < 32
                           ? "not a .tdbn model (file too short: " + std::to_string(n) + " bytes)"
                           : "checksum mismatch: the file is corrupted or truncated",
                       "load", "cut"});
    }
    return out;
}

inline std::vector<Corruption> model_bit_flips(const std::string& bytes, int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<Corruption> out;
    for (int k = 0; k < count; ++k) {
        // Every fourth flip lands in the 24-byte header, the others anywhere.
        const std::size_t at = k % 4 == 0 ? rng() % 24 : rng() % bytes.size();
        const int bit = static_cast<int>(rng() % 8);
        std::string b = bytes;
        b[at] = static_cast<char>(b[at] ^ (1 << bit));
        std::string reason = "checksum mismatch: the file is corrupted or truncated";
        if (at < 8)
            reason = "not a .tdbn model (bad magic bytes)";
        else if (at < 12 && u32_at(b, 8) == 0)
            reason = "model format version 0 is invalid";
        else if (at < 12 && u32_at(b, 8) > kModelFormatVersion)
            reason = "model format version " + std::to_string(u32_at(b, 8)) +
                     " is newer than this build reads";
        char name[40];
        std::snprintf(name, sizeof name, "flip_%07zu_%d", at, bit);
        out.push_back({name, std::move(b), reason, "load", "flip"});
    }
    return out;
}

// Edits of the decoded contents, re-encoded (so the checksum is right).
inline std::vector<Corruption> model_edits(const std::string& bytes) {
    const ModelFileContents original = model_file_decode(bytes, "original").value();
    std::vector<Corruption> out;
    const auto edited = [&](const std::string& name, const std::string& reason, auto edit,
                            const std::string& stage = "load", const std::string& field = "") {
        ModelFileContents c = original;
        edit(c);
        out.push_back({name, model_file_encode(c), reason, stage, field.empty() ? name : field});
    };
    const auto meta = [&](const std::string& key, const nlohmann::json& value,
                          const std::string& name, const std::string& reason) {
        edited(
            "meta_" + key + "_" + name, reason,
            [&](ModelFileContents& c) { c.metadata[key] = value; }, "load", key);
    };
    const std::string in_rate = "not a number in 0.01..10000";
    meta("fps", 0, "zero", "metadata fps is '0', " + in_rate);
    meta("fps", -120, "negative", "metadata fps is '-120', " + in_rate);
    meta("fps", 1e308, "huge", "metadata fps is '1e+308', " + in_rate);
    meta("fps", "fast", "text", "metadata fps is '\"fast\"', " + in_rate);
    meta("fps", 0.02, "too_low_for_step", "metadata fps is '0.02', too low for frame_step 3");
    meta("frame_step", 0, "zero", "metadata frame_step is '0', not a whole number in 1..1000");
    meta("frame_step", -3, "negative",
         "metadata frame_step is '-3', not a whole number in 1..1000");
    meta("frame_step", std::int64_t(1) << 40, "2e40",
         "metadata frame_step is '1099511627776', not a whole number in 1..1000");
    meta("frame_step", 6, "disagrees",
         "metadata frame_step is '6', which disagrees with the model's configuration");
    meta("history", (std::int64_t(1) << 31) + 3, "2e31",
         "metadata history is '2147483651', not a whole number in 1..64");
    meta("history", 3.5, "fraction", "metadata history is '3.5', not a whole number in 1..64");
    meta("history", 0, "zero", "metadata history is '0', not a whole number in 1..64");
    meta("label_units", 0, "zero", "metadata label_units is '0', not a whole number in 1..1000");
    meta("label_units", 1000000, "huge",
         "metadata label_units is '1000000', not a whole number in 1..1000");
    meta("top_mode", "clampd", "unknown",
         "metadata top_mode is '\"clampd\"', neither \"clamped\" nor \"free\"");
    meta("top_mode", "free", "disagrees",
         "metadata top_mode is '\"free\"', which disagrees with the model's configuration");
    meta("gibbs_steps", 0, "zero", "metadata gibbs_steps is '0', not a whole number in 1..1000");
    meta("gibbs_steps", 1 << 30, "huge",
         "metadata gibbs_steps is '1073741824', not a whole number in 1..1000");
    meta("feature_temperature", 0, "zero",
         "metadata feature_temperature is '0', not a number in 0.01..100");
    meta("feature_temperature", -0.6, "negative",
         "metadata feature_temperature is '-0.6', not a number in 0.01..100");
    meta("feature_temperature", 1e308, "huge",
         "metadata feature_temperature is '1e+308', not a number in 0.01..100");
    meta("normaliser_guard", -1, "negative",
         "metadata normaliser_guard is '-1', not a number in 0..1e+06");
    edited(
        "meta_history_missing", "metadata is incomplete",
        [](ModelFileContents& c) { c.metadata.erase("history"); }, "load", "history");
    edited("meta_deep", "metadata nests deeper than 64 levels", [](ModelFileContents& c) {
        nlohmann::json deep = 1;
        for (int i = 0; i < 100; ++i) deep = nlohmann::json::array({deep});
        c.metadata["provenance"] = deep;
    });
    edited("meta_skeleton_convention", "skeleton convention 'acclaimx' is neither acclaim nor bvh",
           [](ModelFileContents& c) { c.metadata["skeleton"]["convention"] = "acclaimx"; });
    edited(
        "meta_skeleton_unit_tiny", "a length unit of 1e-300 m is outside 1e-06..1000 m",
        [](ModelFileContents& c) { c.metadata["skeleton"]["metres_per_unit"] = 1e-300; }, "load",
        "skeleton_unit");
    edited(
        "meta_skeleton_unit_huge", "a length unit of 1e+300 m is outside 1e-06..1000 m",
        [](ModelFileContents& c) { c.metadata["skeleton"]["metres_per_unit"] = 1e300; }, "load",
        "skeleton_unit");
    // Header flags: a raw edit, the checksum recomputed.
    {
        std::string b = bytes;
        b[12] = 1;
        out.push_back({"header_flags", with_checksum(b),
                       "header flags are 1, but this format version defines none (must be 0)",
                       "load", "header"});
    }
    const double nan = std::numeric_limits<double>::quiet_NaN(),
                 inf = std::numeric_limits<double>::infinity();
    const auto tensor = [&](const std::string& name, const std::string& tensor_name, double value,
                            bool single) {
        edited(name,
               "tensor " + tensor_name +
                   " holds a value that is NaN, infinite or too large for its precision",
               [&](ModelFileContents& c) {
                   for (NamedTensor& t : c.tensors)
                       if (t.name == tensor_name) {
                           t.values(0, 0) = value;
                           t.single_precision = single;
                       }
               });
    };
    tensor("tensor_rbm_nan", "rbm.0.W", nan, true);
    tensor("tensor_top_inf", "top.A", inf, true);
    tensor("tensor_top_beyond_float", "top.A", 1e300,
           false);  // stored as f64: infinite as the network's float
    tensor("tensor_sd_inf", "normaliser.sd", inf, false);
    tensor("tensor_seed_nan", "seed.features", nan, false);
    // Finite parameters whose products overflow float: the generated motion is not finite.
    edited(
        "tensor_rbm_overflows", "not finite",
        [](ModelFileContents& c) {
            for (NamedTensor& t : c.tensors)
                if (t.name == "rbm.0.W" || t.name == "rbm.0.b") t.values.setConstant(3e38);
        },
        "generate");
    // A skeleton offset of 1e308 file units: fine as read, infinite in centimetres.
    edited(
        "skeleton_offset_overflows", "non-finite offset",
        [](ModelFileContents& c) {
            c.metadata["skeleton"]["joints"][1]["offset"] = {1e308, 0, 0};
        },
        "bvh");
    return out;
}

}  // namespace tdbn::test
