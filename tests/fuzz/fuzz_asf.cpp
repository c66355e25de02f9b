// libFuzzer target: any bytes into the ASF parser must give a skeleton or an Error, never a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mocap/asf_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    auto r =
        tdbn::asf_parse(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.asf");
    (void)r.ok();
    return 0;
}
