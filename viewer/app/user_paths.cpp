#include "app/user_paths.h"

#include <filesystem>

#include "app/recorder.h"
#include "gait/gait_config.h"
#include "gait/gait_training.h"

namespace tdbn::viewer {

std::string model_label(const std::string& path) {
    std::string label = path.substr(path.find_last_of('/') + 1);
    if (label.size() > 5 && label.ends_with(".tdbn")) label.resize(label.size() - 5);
    return label;
}

std::string model_file_problem(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (path.empty()) return "no model file given";
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) return path + ": no such file";
    if (fs::is_directory(status)) return path + " is a folder, not a model file (.tdbn)";
    return "";
}

std::string save_path_problem(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (path.empty()) return "no file name given to save the model as";
    if (fs::is_directory(path, ec)) return path + " is a folder: give a file name (.tdbn)";
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty() && !fs::is_directory(parent, ec))
        return path + ": the folder " + parent.string() + " does not exist";
    return "";
}

Result<std::string> unused_model_path(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec)) return path;
    const fs::path p(path);
    const std::string dir = p.parent_path().empty() ? "." : p.parent_path().string();
    return numbered_path(dir, p.stem().string() + "-", p.extension().string());
}

std::string data_folder_problem(const std::string& dir, const std::string& skeleton,
                                const std::string& config) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (dir.empty()) return "no data folder given";
    if (!fs::exists(dir, ec)) return dir + ": no such folder";
    if (!fs::is_directory(dir, ec))
        return dir + " is a file: give the folder that holds the skeleton and the motions";
    if (!config.empty()) {
        if (!fs::exists(config, ec)) return config + ": no such configuration file";
        if (fs::is_directory(config, ec)) return config + " is a folder, not a configuration file";
        return "";
    }
    std::string found;
    for (const auto& entry : fs::directory_iterator(dir, ec))
        if (entry.path().extension() == ".asf") found = entry.path().filename().string();
    if (found.empty()) return dir + " holds no skeleton (.asf file)";
    const std::string wanted = skeleton.empty() ? DataConfig{}.skeleton : skeleton;
    if (fs::exists(data_path(dir, wanted), ec)) return "";
    if (!skeleton.empty()) return data_path(dir, wanted) + ": no such skeleton file";
    return dir + " has no " + wanted + " (the default skeleton): give its skeleton, e.g. " + found +
           ", in the skeleton field";
}

std::string default_data_dir(const std::string& assets) {
    for (const std::string& d :
         {std::string("data/cmu/35"), assets + "/../data/cmu/35",
          assets + "/../../shared/data/cmu/35", std::string("../shared/data/cmu/35")})
        if (std::filesystem::exists(d + "/35.asf"))
            return std::filesystem::path(d).lexically_normal().string();
    return "data/cmu/35";
}

}  // namespace tdbn::viewer
