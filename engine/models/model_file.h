#pragma once
// The .tdbn container: JSON metadata plus named matrices, with a checksum. Knows nothing of
// what the matrices mean (see gait/gait_model.h for the TDBN's layout inside it).
//
// Bytes (all integers little-endian):
//   0   8  magic "TDBNMDL\0"
//   8   4  u32 format version (kModelFormatVersion; readers refuse newer versions)
//   12  4  u32 flags, 0 (readers refuse others)
//   16  8  u64 M, length of the metadata
//   24  M  metadata: UTF-8 JSON object. Its "tensors" array lists every matrix as
//          {"name", "rows", "cols", "dtype": "f32"|"f64", "offset", "bytes"}, offset counted
//          from the start of the data section
//   ..     zero padding to a multiple of 16 bytes
//   D      data section: each matrix column-major, in its dtype
//   end-8  u64 FNV-1a 64 of every byte before it
// Files are written to a temporary name and renamed into place.

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"

namespace tdbn {

// 2: gait models name their gaits (gait/gait_model.h); the bytes are laid out as in 1, which
// is still read. 3: gait models may keep the roles their data description named (the skeleton's
// "rig"); laid out as 2. 4: gait models may have a style axis ("styles") and a learned turn (config
// features.turn_input); laid out as 2.
// A writer gives the lowest version that describes its contents.
inline constexpr std::uint32_t kModelFormatVersion = 4;

struct NamedTensor {
    std::string name;
    Eigen::MatrixXd values;
    bool single_precision = true;  // stored as f32 (lossless for float parameters)
};

struct ModelFileContents {
    nlohmann::json metadata = nlohmann::json::object();  // "tensors" is written by the encoder
    std::vector<NamedTensor> tensors;
    std::uint32_t version = kModelFormatVersion;  // written in the header; read from it

    // The tensor called `name`, or nullptr.
    const NamedTensor* find(std::string_view name) const;
};

std::string model_file_encode(const ModelFileContents& contents);
Result<ModelFileContents> model_file_decode(std::string_view bytes, const std::string& source);

Status model_file_write(const std::string& path, const ModelFileContents& contents, bool overwrite);
Result<ModelFileContents> model_file_read(const std::string& path);

}  // namespace tdbn
