// A fresh folder under the temporary directory, removed at the end of the test; and a substring
// check for messages.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace tdbn::test {

struct ScratchDir {
    std::string path;
    explicit ScratchDir(const std::string& name)
        : path((std::filesystem::temp_directory_path() /
                ("tdbn_" + name + "_" + std::to_string(::getpid())))
                   .string()) {
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~ScratchDir() { std::filesystem::remove_all(path); }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& e : std::filesystem::directory_iterator(path))
            out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
};

// The scratch folder of the output rules (tests/core).
struct RulesScratch : ScratchDir {
    RulesScratch() : ScratchDir("rules") {}
};

// Writes `text` to `path` as it is.
inline void write_text(const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
}

inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

}  // namespace tdbn::test
