#pragma once
// Helpers shared by the tests: where fixtures and the CMU data live.

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace tdbn::test {

// tests/fixtures/<name>
inline std::string fixture(const std::string& name) { return std::string(TDBN_TEST_FIXTURES) + "/" + name; }

// The CMU data folder (TDBN_CMU_DIR in the environment, else ../shared/data/cmu), when it exists.
inline std::optional<std::string> cmu_dir() {
    const char* env = std::getenv("TDBN_CMU_DIR");
    const std::string dir = env && *env ? env : TDBN_CMU_DIR_DEFAULT;
    if (std::filesystem::exists(dir + "/35/35.asf")) return dir;
    return std::nullopt;
}

}  // namespace tdbn::test
