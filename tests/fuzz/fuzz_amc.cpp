// libFuzzer target: AMC text for the tiny test skeleton, with the reader's own limits.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mocap/amc_io.h"
#include "mocap/asf_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const tdbn::Skeleton skeleton = tdbn::asf_read(TDBN_TEST_FIXTURES "/tiny.asf").value();
    auto r = tdbn::amc_parse(std::string_view(reinterpret_cast<const char*>(data), size), skeleton,
                             "fuzz.amc");
    (void)r.ok();
    return 0;
}
