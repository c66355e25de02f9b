#pragma once
// The bundled models, loaded from the checkout's assets/models for tests.

#include <doctest/doctest.h>

#include <string>

#include "gait/gait_model.h"

namespace tdbn::test {

// The five bundled models, by the names `--model` takes.
inline constexpr const char* kBundledModels[] = {"original", "r", "s", "rs",
                                                 "original_root_motion"};

// Loads the bundled model `name`; a model that does not load fails the test.
inline GaitModel bundled_model(const std::string& name) {
    auto m = gait_model_load(std::string(TDBN_SOURCE_DIR) + "/assets/models/" + name + ".tdbn");
    REQUIRE_MESSAGE(m.ok(), (m.ok() ? "" : m.error().message));
    return std::move(m).value();
}

// The bundled original model, loaded once.
inline const GaitModel& bundled_original() {
    static const GaitModel m = bundled_model("original");
    return m;
}

}  // namespace tdbn::test
