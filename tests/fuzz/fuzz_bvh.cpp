// libFuzzer target: any bytes into the BVH parser, with the reader's own limits (a frame count
// is bounded by what the text holds, so no cap is needed here to keep memory small).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mocap/bvh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    auto r =
        tdbn::bvh_parse(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.bvh");
    (void)r.ok();
    return 0;
}
