// libFuzzer target: any bytes into the BVH parser.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mocap/bvh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    auto r = tdbn::bvh_parse(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.bvh",
                             {.metres_per_unit = 0.01, .max_frames = 100000});
    (void)r.ok();
    return 0;
}
