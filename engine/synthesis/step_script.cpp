#include "synthesis/step_script.h"

#include <charconv>

#include "core/text_scanner.h"

namespace tdbn {
namespace {

Result<StepScriptItem> item_parse(std::string_view item, const std::string& what) {
    const std::size_t at = item.find('@');
    if (at == std::string_view::npos)
        return Error{what + ": '" + std::string(item) + "' lacks '@step'"};
    StepScriptItem out{item, item.substr(0, at), 0};
    const std::string_view step = item.substr(at + 1);
    const auto [end, ec] = std::from_chars(step.data(), step.data() + step.size(), out.step);
    if (ec != std::errc() || end != step.data() + step.size() || step.empty() || out.step < 0)
        return Error{what + ": bad step '" + std::string(step) + "' in '" + std::string(item) +
                     "'"};
    return out;
}

}  // namespace

bool script_number(std::string_view text, double& out) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

Result<std::vector<StepScriptItem>> step_script_split(std::string_view text,
                                                      const std::string& what) {
    std::vector<StepScriptItem> out;
    for (std::size_t pos = 0;;) {
        std::size_t end = text.find(',', pos);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view item = trim(text.substr(pos, end - pos));
        const bool last = end == text.size();
        pos = end + 1;
        if (item.empty()) {
            if (last && !out.empty()) return out;
            return Error{what + (text.find_first_not_of(" \t") == std::string_view::npos
                                     ? " is empty"
                                     : ": empty item")};
        }
        auto parsed = item_parse(item, what);
        if (!parsed) return parsed.error();
        const StepScriptItem& c = parsed.value();
        if (out.empty() && c.step != 0)
            return Error{what + ": the first item must be at step 0, not " +
                         std::to_string(c.step)};
        if (!out.empty() && c.step <= out.back().step)
            return Error{what + ": step " + std::to_string(c.step) + " is not after step " +
                         std::to_string(out.back().step)};
        out.push_back(c);
        if (last) return out;
    }
}

}  // namespace tdbn
