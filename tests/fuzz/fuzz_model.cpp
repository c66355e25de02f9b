// libFuzzer target: any bytes as a .tdbn model file, read as they are and again with the last 8
// bytes replaced by the right checksum, so that mutations get past it to the header flags, the
// metadata and the tensors. The reader alone: fuzz_model_step builds and steps a generator.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/sha256.h"
#include "gait/gait_model.h"

namespace {

void load(std::string_view bytes) {
    auto contents = tdbn::model_file_decode(bytes, "fuzz.tdbn");
    if (!contents) return;
    auto model = tdbn::gait_model_from_file(contents.value(), "fuzz.tdbn");
    (void)model.ok();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view raw(reinterpret_cast<const char*>(data), size);
    load(raw);
    if (size < 8) return 0;
    std::string fixed(raw);
    const std::uint64_t sum = tdbn::fnv1a64(std::string_view(fixed).substr(0, size - 8));
    for (int i = 0; i < 8; ++i)
        fixed[size - 8 + static_cast<std::size_t>(i)] = static_cast<char>((sum >> (8 * i)) & 0xff);
    if (fixed != raw) load(fixed);
    return 0;
}
