#pragma once
// The shape shared by the command and heading scripts: comma-separated "VALUE@STEP" items. Steps
// are whole numbers; the first is 0 and each is after the one before. A trailing comma is allowed.

#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"

namespace tdbn {

struct StepScriptItem {
    std::string_view item;   // the whole item, trimmed (for error messages)
    std::string_view value;  // the part before '@', for the caller to parse
    int step = 0;
};

// Whether all of `text` is a number (no leading '+', no spaces); the number goes into `out`.
bool script_number(std::string_view text, double& out);

// Splits `text` into items and checks their steps. `what` starts every error ("heading script"),
// which names the offending item. The views point into `text`.
Result<std::vector<StepScriptItem>> step_script_split(std::string_view text,
                                                      const std::string& what);

}  // namespace tdbn
