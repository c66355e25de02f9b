// libFuzzer target: the data description as the command line gives it (cli/data_options.h):
// each input line is one option, "s FILE" --skeleton, "g NAME=A,B" --gait, "h NAME=C" --held-out,
// "c FILE" --seed-clip, applied to the reference configuration. A description that is accepted
// must pass gait_config_validate again and read back from the model file's JSON form.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "data_options.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    tdbn::cli::DataOptions options;
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        if (line.size() < 2 || line[1] != ' ') continue;
        const std::string value(line.substr(2));
        switch (line[0]) {
            case 's':
                options.skeleton = value;
                break;
            case 'g':
                options.gaits.push_back(value);
                break;
            case 'h':
                options.held_out.push_back(value);
                break;
            case 'c':
                options.seed_clip = value;
                break;
            default:
                break;
        }
    }
    tdbn::GaitConfig config;
    if (!options.apply(config)) return 0;
    if (!tdbn::gait_config_validate(config, "fuzz")) __builtin_trap();
    auto again = tdbn::gait_config_parse(tdbn::gait_config_to_json(config), "fuzz (written)");
    if (!again) __builtin_trap();
    return 0;
}
