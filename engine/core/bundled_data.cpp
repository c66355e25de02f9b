#include "core/bundled_data.h"

#include <filesystem>

namespace tdbn {

namespace fs = std::filesystem;

std::string program_dir() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : self.parent_path().string();
}

std::vector<std::string> bundled_data_candidates(const std::string& part,
                                                 const std::string& build_tree_dir) {
    std::vector<std::string> places;
    if (const std::string self = program_dir(); !self.empty())
        places.push_back((fs::path(self) / ".." / "share" / "tdbn" / part).lexically_normal());
    if (!build_tree_dir.empty()) places.push_back(build_tree_dir);
    return places;
}

namespace {

std::string listed(const std::vector<std::string>& places) {
    std::string text;
    for (const std::string& p : places) text += (text.empty() ? "" : ", ") + p;
    return text.empty() ? "nowhere (the program's location is unknown)" : text;
}

}  // namespace

Result<std::string> bundled_data_find(const std::string& part, const std::string& build_tree_dir) {
    const std::vector<std::string> places = bundled_data_candidates(part, build_tree_dir);
    std::error_code ec;
    for (const std::string& p : places)
        if (fs::is_directory(p, ec)) return p;
    return Error{"no bundled " + part + " folder found: looked in " + listed(places)};
}

Result<std::string> model_path_resolve(const std::string& name_or_path,
                                       const std::string& build_tree_models_dir) {
    std::error_code ec;
    const bool is_path = name_or_path.find('/') != std::string::npos ||
                         name_or_path.ends_with(".tdbn") || name_or_path.empty();
    if (is_path || fs::exists(name_or_path, ec)) return name_or_path;
    const std::vector<std::string> places =
        bundled_data_candidates("models", build_tree_models_dir);
    std::string looked;
    for (const std::string& p : places) {
        const std::string file = p + "/" + name_or_path + ".tdbn";
        if (fs::is_regular_file(file, ec)) return file;
        looked += (looked.empty() ? "" : ", ") + file;
    }
    return Error{
        name_or_path + ": no such model file, nor a bundled model (looked for " +
        (looked.empty() ? std::string("nothing: the program's location is unknown") : looked) +
        ")"};
}

}  // namespace tdbn
