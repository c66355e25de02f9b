#include "synthesis/heading_script.h"

#include <cmath>

#include "synthesis/step_script.h"

namespace tdbn {

Result<std::vector<HeadingChange>> heading_script_parse(const std::string& text) {
    auto items = step_script_split(text, "heading script");
    if (!items) return items.error();
    std::vector<HeadingChange> out;
    for (const StepScriptItem& item : items.value()) {
        HeadingChange c;
        c.step = item.step;
        const std::string_view degrees = item.value;
        if (!script_number(degrees, c.degrees) || !std::isfinite(c.degrees) ||
            std::abs(c.degrees) > 1e6)
            return Error{"heading script: bad heading '" + std::string(degrees) + "' in '" +
                         std::string(item.item) + "' (degrees)"};
        out.push_back(c);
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
