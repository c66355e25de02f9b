#include "synthesis/motion_csv.h"

#include "core/text_scanner.h"

namespace tdbn {

std::string motion_csv_format(const Skeleton& s, const Motion& m, const std::vector<double>& commands) {
    std::string out = "step,time_s,command";
    for (int c = 0; c < s.channel_count(); ++c) out += "," + s.channel_label(c);
    out += '\n';
    auto num = [&](double v) { append_shortest(out, v); };
    for (int f = 0; f < m.frame_count(); ++f) {
        out += std::to_string(f);
        out += ',';
        num(f / m.fps);
        out += ',';
        num(f < static_cast<int>(commands.size()) ? commands[f] : 0.0);
        for (int c = 0; c < m.channel_count(); ++c) {
            out += ',';
            num(m.values(c, f));
        }
        out += '\n';
    }
    return out;
}

}  // namespace tdbn
