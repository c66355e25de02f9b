#pragma once
// Where the bundled data (models, shaders) of a program is: an installed program finds it from
// its own location, <program folder>/../share/tdbn/<part>, whatever the working folder; a
// program run from its build tree finds it in the checkout it was built from.

#include <string>
#include <vector>

#include "core/result.h"

namespace tdbn {

// The folder of the running program (from /proc/self/exe), or "" when it cannot be read.
std::string program_dir();

// The places looked at for the bundled data part `part` ("models", "shaders"), in order:
// <program folder>/../share/tdbn/<part>, then `build_tree_dir` when not empty.
std::vector<std::string> bundled_data_candidates(const std::string& part,
                                                 const std::string& build_tree_dir);

// The first of bundled_data_candidates(part, build_tree_dir) that is a folder, or an error
// naming every place looked at.
Result<std::string> bundled_data_find(const std::string& part, const std::string& build_tree_dir);

// `name_or_path` when it names an existing file or a path (holds '/' or ends in ".tdbn");
// otherwise the bundled model <models folder>/<name>.tdbn (e.g. "original"), or an error naming
// the places looked at.
Result<std::string> model_path_resolve(const std::string& name_or_path,
                                       const std::string& build_tree_models_dir);

}  // namespace tdbn
