#include "synthesis/command_script.h"

#include <charconv>

#include "core/text_scanner.h"

namespace tdbn {

Result<std::vector<CommandChange>> command_script_parse(const std::string& text) {
    std::vector<CommandChange> out;
    std::size_t pos = 0;
    while (pos <= text.size()) {
        std::size_t end = text.find(',', pos);
        if (end == std::string::npos) end = text.size();
        const std::string_view item = trim(std::string_view(text).substr(pos, end - pos));
        pos = end + 1;
        if (item.empty()) {
            if (end == text.size() && !out.empty()) break;
            return Error{"command script: empty item"};
        }
        const std::size_t at = item.find('@');
        if (at == std::string_view::npos) return Error{"command script: '" + std::string(item) + "' lacks '@step'"};
        const std::string_view name = item.substr(0, at), step_text = item.substr(at + 1);
        CommandChange c;
        if (name == "walk") c.value = 0.0;
        else if (name == "run") c.value = 1.0;
        else {
            double v = -1;
            const auto [p, ec] = std::from_chars(name.data(), name.data() + name.size(), v);
            if (ec != std::errc() || p != name.data() + name.size() || !(v >= 0.0 && v <= 1.0))
                return Error{"command script: unknown command '" + std::string(name) + "' (walk, run or a value in [0, 1])"};
            c.value = v;
        }
        const auto [p, ec] = std::from_chars(step_text.data(), step_text.data() + step_text.size(), c.step);
        if (ec != std::errc() || p != step_text.data() + step_text.size() || c.step < 0)
            return Error{"command script: bad step '" + std::string(step_text) + "' in '" + std::string(item) + "'"};
        if (!out.empty() && c.step <= out.back().step)
            return Error{"command script: step " + std::to_string(c.step) + " is not after step " + std::to_string(out.back().step)};
        if (out.empty() && c.step != 0) return Error{"command script: the first command must be at step 0"};
        out.push_back(c);
        if (end == text.size()) break;
    }
    if (out.empty()) return Error{"command script is empty"};
    return out;
}

double command_at(const std::vector<CommandChange>& script, int step) {
    double v = script.empty() ? 0.0 : script.front().value;
    for (const auto& c : script)
        if (c.step <= step) v = c.value;
    return v;
}

}  // namespace tdbn
