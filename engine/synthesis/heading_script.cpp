#include "synthesis/heading_script.h"

#include <charconv>
#include <cmath>

#include "core/text_scanner.h"

namespace tdbn {

Result<std::vector<HeadingChange>> heading_script_parse(const std::string& text) {
    std::vector<HeadingChange> out;
    std::size_t pos = 0;
    while (pos <= text.size()) {
        std::size_t end = text.find(',', pos);
        if (end == std::string::npos) end = text.size();
        const std::string_view item = trim(std::string_view(text).substr(pos, end - pos));
        pos = end + 1;
        const std::size_t at = item.find('@');
        if (item.empty() || at == std::string_view::npos) return Error{"heading script: '" + std::string(item) + "' is not DEGREES@STEP"};
        HeadingChange c;
        const std::string_view degrees = item.substr(0, at), step = item.substr(at + 1);
        const auto [p1, e1] = std::from_chars(degrees.data(), degrees.data() + degrees.size(), c.degrees);
        if (e1 != std::errc() || p1 != degrees.data() + degrees.size() || !std::isfinite(c.degrees) || std::abs(c.degrees) > 1e6)
            return Error{"heading script: bad heading '" + std::string(degrees) + "' in '" + std::string(item) + "' (degrees)"};
        const auto [p2, e2] = std::from_chars(step.data(), step.data() + step.size(), c.step);
        if (e2 != std::errc() || p2 != step.data() + step.size() || c.step < 0)
            return Error{"heading script: bad step '" + std::string(step) + "' in '" + std::string(item) + "'"};
        if (out.empty() && c.step != 0) return Error{"heading script: the first heading must be at step 0"};
        if (!out.empty() && c.step <= out.back().step)
            return Error{"heading script: step " + std::to_string(c.step) + " is not after step " + std::to_string(out.back().step)};
        out.push_back(c);
        if (end == text.size()) break;
    }
    return out;
}

double heading_at(const std::vector<HeadingChange>& script, int step) {
    double degrees = 0;
    for (const HeadingChange& c : script)
        if (c.step <= step) degrees = c.degrees;
    return degrees;
}

std::vector<double> heading_sequence(const std::vector<HeadingChange>& script, int steps) {
    std::vector<double> out(static_cast<std::size_t>(std::max(steps, 0)), 0.0);
    for (int s = 0; s < steps; ++s) out[static_cast<std::size_t>(s)] = heading_at(script, s);
    return out;
}

}  // namespace tdbn
