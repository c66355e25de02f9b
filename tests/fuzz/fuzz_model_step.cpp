// libFuzzer target: a .tdbn model that loads builds a GaitGenerator and steps it. Split from
// fuzz_model (the reader alone) so that the reader gets its million runs; the input is fixed up
// with the right checksum, as in fuzz_model.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/sha256.h"
#include "gait/gait_model.h"
#include "synthesis/gait_generator.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 8) return 0;
    std::string bytes(reinterpret_cast<const char*>(data), size);
    const std::uint64_t sum = tdbn::fnv1a64(std::string_view(bytes).substr(0, size - 8));
    for (int i = 0; i < 8; ++i)
        bytes[size - 8 + static_cast<std::size_t>(i)] = static_cast<char>((sum >> (8 * i)) & 0xff);
    auto contents = tdbn::model_file_decode(bytes, "fuzz.tdbn");
    if (!contents) return 0;
    auto model = tdbn::gait_model_from_file(contents.value(), "fuzz.tdbn");
    if (!model) return 0;
    const int gaits = model.value().gaits.count();
    tdbn::GaitGenerator generator(model.value());
    for (int s = 0; s < 4; ++s) generator.step(tdbn::GaitCommand::single(s % gaits));
    volatile double sink = generator.frame().empty() ? 0.0 : generator.frame()[0];
    (void)sink;
    return 0;
}
