// libFuzzer target: any bytes as a configuration file (gait/gait_config.h). A configuration that
// parses must also pass gait_config_validate (one set of rules) and read back from its own full
// JSON form to the same JSON: anything else is a finding (a trap).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "gait/gait_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto config = tdbn::gait_config_parse_text(text, "fuzz.json");
    if (!config) return 0;
    if (!tdbn::gait_config_validate(config.value(), "fuzz.json")) __builtin_trap();
    const nlohmann::json full = tdbn::gait_config_to_json(config.value());
    auto again = tdbn::gait_config_parse(full, "fuzz.json (written)");
    if (!again || tdbn::gait_config_to_json(again.value()) != full) __builtin_trap();
    return 0;
}
