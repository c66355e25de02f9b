#include "synthesis/motion_csv.h"

#include "core/text_scanner.h"

namespace tdbn {

std::string motion_csv_format(const Skeleton& s, const Motion& m, const GaitVocabulary& gaits,
                              const std::vector<GaitCommand>& commands) {
    std::string out = "step,time_s";
    // Appended piece by piece: GCC 12 warns falsely on `"," + std::string` (PR 105329).
    for (const std::string& g : gaits.names) (out += ",command.") += g;
    for (int c = 0; c < s.channel_count(); ++c) (out += ',') += s.channel_label(c);
    out += '\n';
    auto num = [&](double v) { append_shortest(out, v); };
    for (int f = 0; f < m.frame_count(); ++f) {
        out += std::to_string(f);
        out += ',';
        num(f / m.fps);
        const GaitCommand c = f < static_cast<int>(commands.size())
                                  ? commands[static_cast<std::size_t>(f)]
                                  : GaitCommand{};
        for (int g = 0; g < gaits.count(); ++g) {
            out += ',';
            num(c.weight[static_cast<std::size_t>(g)]);
        }
        for (int ch = 0; ch < m.channel_count(); ++ch) {
            out += ',';
            num(m.values(ch, f));
        }
        out += '\n';
    }
    return out;
}

}  // namespace tdbn
