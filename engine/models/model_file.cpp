#include "models/model_file.h"

#include <cstring>

#include "core/atomic_file.h"
#include "core/sha256.h"
#include "core/text_scanner.h"

namespace tdbn {
namespace {

constexpr char kMagic[8] = {'T', 'D', 'B', 'N', 'M', 'D', 'L', '\0'};
constexpr std::size_t kHeader = 24;
constexpr std::uint64_t kMaxMetadata = 64u << 20;
constexpr std::int64_t kMaxElements = std::int64_t(1) << 31;
constexpr int kMaxMetadataDepth = 64;
struct TooDeep {};

template <class T>
void put(std::string& out, T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i)
        out.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xff));
}
template <class T>
T get(std::string_view in, std::size_t at) {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
        v |= static_cast<std::uint64_t>(static_cast<unsigned char>(in[at + i])) << (8 * i);
    return static_cast<T>(v);
}

}  // namespace

const NamedTensor* ModelFileContents::find(std::string_view name) const {
    for (const auto& t : tensors)
        if (t.name == name) return &t;
    return nullptr;
}

std::string model_file_encode(const ModelFileContents& c) {
    nlohmann::json meta = c.metadata;
    nlohmann::json table = nlohmann::json::array();
    std::string data;
    for (const NamedTensor& t : c.tensors) {
        const std::size_t offset = data.size();
        if (t.single_precision) {
            for (Eigen::Index i = 0; i < t.values.size(); ++i) {
                const float f = static_cast<float>(t.values.data()[i]);
                std::uint32_t bits;
                std::memcpy(&bits, &f, 4);
                put<std::uint32_t>(data, bits);
            }
        } else {
            for (Eigen::Index i = 0; i < t.values.size(); ++i) {
                std::uint64_t bits;
                std::memcpy(&bits, &t.values.data()[i], 8);
                put<std::uint64_t>(data, bits);
            }
        }
        table.push_back({{"name", t.name},
                         {"rows", t.values.rows()},
                         {"cols", t.values.cols()},
                         {"dtype", t.single_precision ? "f32" : "f64"},
                         {"offset", offset},
                         {"bytes", data.size() - offset}});
    }
    meta["tensors"] = table;
    const std::string json = meta.dump();
    std::string out(kMagic, 8);
    put<std::uint32_t>(out, c.version);
    put<std::uint32_t>(out, 0);
    put<std::uint64_t>(out, json.size());
    out += json;
    while (out.size() % 16) out.push_back('\0');
    out += data;
    put<std::uint64_t>(out, fnv1a64(out));
    return out;
}

Result<ModelFileContents> model_file_decode(std::string_view b, const std::string& src) {
    auto fail = [&](const std::string& what) { return Error{src + ": " + what}; };
    if (b.size() < kHeader + 8)
        return fail("not a .tdbn model (file too short: " + std::to_string(b.size()) + " bytes)");
    if (std::memcmp(b.data(), kMagic, 8) != 0) return fail("not a .tdbn model (bad magic bytes)");
    const auto version = get<std::uint32_t>(b, 8);
    if (version > kModelFormatVersion)
        return fail("model format version " + std::to_string(version) +
                    " is newer than this build reads (" + std::to_string(kModelFormatVersion) +
                    "); update tdbn");
    if (version == 0) return fail("model format version 0 is invalid");
    const std::uint64_t stored = get<std::uint64_t>(b, b.size() - 8);
    if (stored != fnv1a64(b.substr(0, b.size() - 8)))
        return fail("checksum mismatch: the file is corrupted or truncated");
    if (const auto flags = get<std::uint32_t>(b, 12); flags != 0)
        return fail("header flags are " + std::to_string(flags) +
                    ", but this format version defines none (must be 0)");
    const auto meta_len = get<std::uint64_t>(b, 16);
    if (meta_len > kMaxMetadata || kHeader + meta_len > b.size() - 8)
        return fail("metadata length out of range");
    ModelFileContents c;
    c.version = version;
    try {
        // Copying and printing JSON recurse: a deeper nesting could overflow the stack.
        c.metadata =
            nlohmann::json::parse(b.substr(kHeader, meta_len),
                                  [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
                                      if (depth > kMaxMetadataDepth) throw TooDeep{};
                                      return true;
                                  });
    } catch (const TooDeep&) {
        return fail("metadata nests deeper than " + std::to_string(kMaxMetadataDepth) + " levels");
    } catch (const std::exception& e) {
        return fail(std::string("metadata is not valid JSON: ") + e.what());
    }
    if (!c.metadata.is_object() || !c.metadata.contains("tensors") ||
        !c.metadata["tensors"].is_array())
        return fail("metadata has no tensor table");
    std::size_t data_start = kHeader + meta_len;
    while (data_start % 16) ++data_start;
    const std::size_t data_end = b.size() - 8;
    if (data_start > data_end) return fail("data section missing");
    try {
        for (const auto& e : c.metadata["tensors"]) {
            NamedTensor t;
            t.name = e.at("name").get<std::string>();
            const std::int64_t rows = e.at("rows").get<std::int64_t>(),
                               cols = e.at("cols").get<std::int64_t>();
            const std::string dtype = e.at("dtype").get<std::string>();
            const std::uint64_t offset = e.at("offset").get<std::uint64_t>(),
                                bytes = e.at("bytes").get<std::uint64_t>();
            if (rows < 0 || cols < 0 || (cols > 0 && rows > kMaxElements / cols))
                return fail("tensor '" + t.name + "' has an invalid shape");
            if (dtype != "f32" && dtype != "f64")
                return fail("tensor '" + t.name + "' has unknown dtype '" + dtype + "'");
            t.single_precision = dtype == "f32";
            const std::uint64_t width = t.single_precision ? 4 : 8;
            if (bytes != static_cast<std::uint64_t>(rows * cols) * width)
                return fail("tensor '" + t.name + "' size does not match its shape");
            if (offset > data_end - data_start || bytes > data_end - data_start - offset)
                return fail("tensor '" + t.name + "' lies outside the data section");
            t.values.resize(rows, cols);
            const std::size_t at = data_start + offset;
            for (Eigen::Index i = 0; i < t.values.size(); ++i) {
                if (t.single_precision) {
                    const auto bits = get<std::uint32_t>(b, at + 4 * static_cast<std::size_t>(i));
                    float f;
                    std::memcpy(&f, &bits, 4);
                    t.values.data()[i] = f;
                } else {
                    const auto bits = get<std::uint64_t>(b, at + 8 * static_cast<std::size_t>(i));
                    std::memcpy(&t.values.data()[i], &bits, 8);
                }
            }
            c.tensors.push_back(std::move(t));
        }
    } catch (const nlohmann::json::exception& e) {
        return fail(std::string("tensor table is malformed: ") + e.what());
    }
    c.metadata.erase("tensors");
    return c;
}

Status model_file_write(const std::string& path, const ModelFileContents& contents,
                        bool overwrite) {
    return file_write_atomic(path, model_file_encode(contents), overwrite);
}

Result<ModelFileContents> model_file_read(const std::string& path) {
    auto bytes = file_read_all(path, std::size_t(1) << 30);
    if (!bytes) return bytes.error();
    return model_file_decode(bytes.value(), path);
}

}  // namespace tdbn
