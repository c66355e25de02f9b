#pragma once
// Writing output files so that a failure never leaves a half-written file behind:
// the content goes to "<path>.tmp-<pid>" and is renamed over `path` only when complete.

#include <string>
#include <string_view>

#include "core/result.h"

namespace tdbn {

// Writes `bytes` to `path` atomically. With `overwrite` false, an existing file is an error.
Status file_write_atomic(const std::string& path, std::string_view bytes, bool overwrite = true);

}  // namespace tdbn
