#pragma once
// Helpers shared by the tests: where fixtures and the CMU data live.

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace tdbn::test {

// tests/fixtures/<name>
inline std::string fixture(const std::string& name) {
    return std::string(TDBN_TEST_FIXTURES) + "/" + name;
}

// The CMU data folder the tests read: TDBN_CMU_DIR from the environment when set (then the only
// place looked at), else the build's default (../shared/data/cmu).
inline std::string cmu_dir_configured() {
    const char* env = std::getenv("TDBN_CMU_DIR");
    return env && *env ? env : TDBN_CMU_DIR_DEFAULT;
}

// True when TDBN_REQUIRE_DATA=1 (set by .ci/run): a data test must not skip.
inline bool data_required() {
    const char* env = std::getenv("TDBN_REQUIRE_DATA");
    return env && std::string(env) == "1";
}

// The CMU data folder when it holds `subject` (<dir>/<subject>/<subject>.asf). Otherwise the
// calling test case fails when data is required, else notes the skip; the caller then returns.
inline std::optional<std::string> cmu_dir(const std::string& subject = "35") {
    const std::string dir = cmu_dir_configured();
    const std::string asf = dir + "/" + subject + "/" + subject + ".asf";
    if (std::filesystem::exists(asf)) return dir;
    if (data_required())
        FAIL(asf << " not found and TDBN_REQUIRE_DATA=1: this data test cannot skip");
    MESSAGE(asf << " not found; skipped (TDBN_REQUIRE_DATA=1 makes this a failure)");
    return std::nullopt;
}

}  // namespace tdbn::test
