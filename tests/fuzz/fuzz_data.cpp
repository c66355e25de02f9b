// libFuzzer target: the data description as the command line gives it (gait/data_options.h):
// each input line is one option, "s FILE" --skeleton, "g NAME=A,B" --gait, "h NAME=C" --held-out
// (also a label pattern), "c FILE" --seed-clip, "l PATTERN" --labels, "t NAME" --style,
// "r ROLE=JOINT" --rig, "u METRES" --bvh-unit, "a MODE" --angles, applied to the reference
// configuration as `tdbn train` applies them (config_with_options, its labels read from a folder of
// Bandai-like file names); and "f FILE" a file name the label pattern is tried on (clip_label). A
// description that is accepted must pass gait_config_validate again and read back from the model
// file's JSON form.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "gait/clip_labels.h"
#include "gait/data_options.h"

namespace {

// The folder's name (plain storage: still there when the exit handler removes the folder).
char g_folder[] = "/tmp/tdbn-fuzz-labels-XXXXXX";

// A folder, made once and removed at exit, of empty files named as the Bandai Namco clips are
// (and two that are not).
const std::string& label_folder() {
    static const std::string dir = [] {
        char* name = g_folder;
        if (!mkdtemp(name)) std::abort();
        std::atexit([] { std::filesystem::remove_all(g_folder); });
        for (const char* f : {"dataset-2_walk_normal_001.bvh", "dataset-2_walk_active_002.bvh",
                              "dataset-2_run_normal_001.bvh", "dataset-2_run_exhausted_003.bvh",
                              "dataset-2_walk-turn-left_youthful_004.bvh",
                              "dataset-1_dash_angry_001.bvh", "notes.txt", "walk.amc"})
            std::ofstream(std::string(name) + "/" + f);
        return std::string(name);
    }();
    return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    tdbn::DataOptions options;
    std::string file;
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
            case 'l':
                options.labels = value;
                break;
            case 't':
                options.styles.push_back(value);
                break;
            case 'r':
                options.rig.push_back(value);
                break;
            case 'u':
                options.bvh_unit = value;
                break;
            case 'a':
                options.angles = value;
                break;
            case 'f':
                file = value;
                break;
            default:
                break;
        }
    }
    if (!options.labels.empty()) {
        tdbn::GaitVocabulary gaits, styles;
        for (const std::string& g : options.gaits) gaits.names.push_back(g.substr(0, g.find('=')));
        styles.names = options.styles;
        (void)tdbn::clip_label(options.labels, file, gaits, styles);
    }
    // As `tdbn train` reads it: applied, labels expanded over the folder, validated.
    auto made = tdbn::config_with_options("", options, label_folder());
    if (!made) return 0;
    const tdbn::GaitConfig& config = made.value();
    for (const auto& g : config.data.gaits)
        for (const std::string& clip : g.clips) (void)tdbn::clip_style(config.data, clip);
    if (!tdbn::gait_config_validate(config, "fuzz")) __builtin_trap();
    auto again = tdbn::gait_config_parse(tdbn::gait_config_to_json(config), "fuzz (written)");
    if (!again) __builtin_trap();
    return 0;
}
