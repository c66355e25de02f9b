// Headless frame capture (OSMesa, software GL): the bundled original model on a fixed command
// script, fixed frames compared with golden PNGs in tests/golden, and the joints in the image
// against an independent forward kinematics (render/renderer.h).
// TDBN_REGENERATE_GOLDEN=1 rewrites the goldens (then look at them).
#include <doctest/doctest.h>
#include <stb/stb_image.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>
#include <span>
#include <string>
#include <vector>

#include "capture/png_file.h"
#include "viewer/headless_app.h"

using namespace tdbn::viewer;

namespace {

constexpr int kChannelTolerance =
    3;  // llvmpipe edge pixels can differ by a unit or so between CPUs
constexpr double kMaxDifferingFraction = 0.005;

struct Comparison {
    double differing_fraction = 0;
    int largest_difference = 0;
};

Comparison compare(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b,
                   std::vector<unsigned char>& diff) {
    Comparison c;
    diff.assign(a.size(), 0);
    int differing = 0;
    for (std::size_t p = 0; p + 2 < a.size(); p += 3) {
        int worst = 0;
        for (int k = 0; k < 3; ++k)
            worst = std::max(worst, std::abs(int(a[p + k]) - int(b[p + k])));
        c.largest_difference = std::max(c.largest_difference, worst);
        if (worst > kChannelTolerance) {
            ++differing;
            diff[p] = 255;  // red where outside the tolerance, grey where within
        } else {
            diff[p] = diff[p + 1] = diff[p + 2] =
                static_cast<unsigned char>(std::min(255, 40 + worst * 16));
        }
    }
    c.differing_fraction = static_cast<double>(differing) / static_cast<double>(a.size() / 3);
    return c;
}

// Joint positions (metres) of one frame of an Acclaim skeleton, computed here with GLM from the
// skeleton's description (parents, offsets, axis frames C, channel order, unit) by the ASF rule
//   R_j = R_parent C_j M_j C_j^T,  M_j = the joint's rotations, the first listed applied first,
//   p_j = p_parent + R_parent offset_j (translation channels replacing offset components)
// and none of the engine's kinematics or rotation code: the renderer draws the engine's FK, this
// is what it must agree with.
std::vector<glm::dvec3> acclaim_joint_positions(const tdbn::Skeleton& s,
                                                std::span<const double> frame) {
    REQUIRE(s.convention() == tdbn::EulerConvention::kFirstAppliedFirst);
    const int n = s.joint_count();
    std::vector<glm::dvec3> position(static_cast<std::size_t>(n));
    std::vector<glm::dmat3> orientation(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) {
        glm::dvec3 offset(s.offset(j).x(), s.offset(j).y(), s.offset(j).z());
        glm::dmat3 m(1.0);
        for (int c = s.channel_begin(j); c < s.channel_begin(j + 1); ++c) {
            const int axis = tdbn::channel_axis(s.channel(c));
            if (!tdbn::channel_is_rotation(s.channel(c))) {
                offset[axis] = frame[static_cast<std::size_t>(c)];
                continue;
            }
            glm::dvec3 about(0.0);
            about[axis] = 1.0;
            m = glm::dmat3(glm::rotate(glm::dmat4(1.0),
                                       glm::radians(frame[static_cast<std::size_t>(c)]), about)) *
                m;
        }
        glm::dmat3 frame_c;
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) frame_c[k][r] = s.axis(j)(r, k);  // GLM: [column][row]
        const glm::dmat3 local = frame_c * m * glm::transpose(frame_c);
        const glm::dvec3 step = offset * s.metres_per_unit();
        const int p = s.parent(j);
        position[static_cast<std::size_t>(j)] =
            p < 0 ? step
                  : position[static_cast<std::size_t>(p)] +
                        orientation[static_cast<std::size_t>(p)] * step;
        orientation[static_cast<std::size_t>(j)] =
            p < 0 ? local : orientation[static_cast<std::size_t>(p)] * local;
    }
    return position;
}

// Pixel position (from the top left) of a world point under view-projection `vp`.
glm::dvec2 to_pixels(const glm::dmat4& vp, const glm::dvec3& p) {
    const glm::dvec4 clip = vp * glm::dvec4(p, 1.0);
    return {(clip.x / clip.w * 0.5 + 0.5) * kWidth, (0.5 - clip.y / clip.w * 0.5) * kHeight};
}

}  // namespace

TEST_CASE(
    "headless frames of the bundled original model, travelling and turning, match the golden "
    "images") {
    // Walk, run, walk; a quarter turn to the left from step 150: the character travels by its
    // feet, the follow camera keeps it framed, the floor runs on under it.
    Headless h("walk@0,run@100,walk@200", false, false, kWidth, kHeight, "0@0,90@150");
    REQUIRE_MESSAGE(h.ok, h.error);
    const bool regenerate = std::getenv("TDBN_REGENERATE_GOLDEN") != nullptr;
    for (const int step : {90, 110, 190, 210, 280}) {
        h.run_to(step);
        REQUIRE(h.app.view().step == step);
        const auto actual = h.pixels();
        char name[64];
        std::snprintf(name, sizeof name, "frame_step%03d", step);
        const std::string golden = std::string(TDBN_SOURCE_DIR) + "/tests/golden/" + name + ".png";
        std::string error;
        if (regenerate) {
            REQUIRE_MESSAGE(png_write_rgb(golden, kWidth, kHeight, actual.data(), error), error);
            MESSAGE("regenerated " << golden);
            continue;
        }
        int w = 0, hh = 0, channels = 0;
        unsigned char* loaded = stbi_load(golden.c_str(), &w, &hh, &channels, 3);
        REQUIRE_MESSAGE(loaded != nullptr,
                        golden << ": missing or unreadable (TDBN_REGENERATE_GOLDEN=1 makes it)");
        const std::vector<unsigned char> expected(loaded,
                                                  loaded + static_cast<std::size_t>(w) * hh * 3);
        stbi_image_free(loaded);
        REQUIRE(w == kWidth);
        REQUIRE(hh == kHeight);
        std::vector<unsigned char> diff;
        const Comparison c = compare(actual, expected, diff);
        INFO("step " << step << ": " << c.differing_fraction * 100
                     << "% of pixels differ by more than " << kChannelTolerance << " (largest "
                     << c.largest_difference << ")");
        MESSAGE("step " << step << ": " << c.differing_fraction * 100
                        << "% of pixels outside the tolerance, largest difference "
                        << c.largest_difference);
        if (c.differing_fraction > kMaxDifferingFraction) {
            png_write_rgb(std::string(name) + ".actual.png", kWidth, kHeight, actual.data(), error);
            png_write_rgb(std::string(name) + ".diff.png", kWidth, kHeight, diff.data(), error);
            MESSAGE("wrote " << name << ".actual.png and " << name
                             << ".diff.png in the test's working folder");
        }
        CHECK(c.differing_fraction <= kMaxDifferingFraction);
    }
}

TEST_CASE(
    "every joint appears in the image where an independent forward kinematics and the camera put "
    "it") {
    Headless h("walk@0,run@100");
    REQUIRE_MESSAGE(h.ok, h.error);
    h.app.set_joint_markers(JointMarkers::kIds);
    for (const int step : {60, 130}) {
        h.run_to(step);
        const auto rgb = h.pixels();
        // The shown character's channel values this frame (a scripted run poses the latest step).
        const tdbn::viewer::Character& shown = h.app.character(h.app.state().variant);
        const std::vector<glm::dvec3> joints =
            acclaim_joint_positions(shown.model().skeleton, shown.frame());
        const glm::dmat4 vp(h.app.view_projection(kWidth, kHeight));
        std::vector<glm::dvec2> expected;
        for (const glm::dvec3& p : joints) expected.push_back(to_pixels(vp, p));
        const int n = static_cast<int>(expected.size());
        REQUIRE(n > 20);
        // Centroid of each joint's marker (colour (j + 1, 0, 255)); pixel centres at +0.5.
        std::vector<glm::dvec3> sum(static_cast<std::size_t>(n), glm::dvec3(0));
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const unsigned char* p = &rgb[(static_cast<std::size_t>(y) * kWidth + x) * 3];
                if (p[1] == 0 && p[2] == 255 && p[0] >= 1 && p[0] <= n)
                    sum[p[0] - 1u] += glm::dvec3(x + 0.5, y + 0.5, 1);
            }
        int found = 0;
        double worst = 0;
        for (int j = 0; j < n; ++j) {
            // A later marker within a few pixels may cover this one (it is drawn on top), and the
            // floor a marker within 2 cm of it (a planted foot's toe joint).
            bool covered = joints[static_cast<std::size_t>(j)].y < 0.02;
            for (int k = j + 1; k < n; ++k)
                covered |= std::abs(expected[k].x - expected[j].x) < 4 &&
                           std::abs(expected[k].y - expected[j].y) < 4;
            const glm::dvec3 s = sum[static_cast<std::size_t>(j)];
            if (s.z == 0) {
                CHECK_MESSAGE(covered, "joint " << j << " is missing from the image (expected at "
                                                << expected[j].x << ", " << expected[j].y << ")");
                continue;
            }
            ++found;
            const double error = std::hypot(s.x / s.z - expected[j].x, s.y / s.z - expected[j].y);
            worst = std::max(worst, covered ? 0.0 : error);
            CHECK_MESSAGE(error <= (covered ? 2.0 : 1.0),
                          "joint " << j << " at step " << step << " is " << error
                                   << " px from where it should be");
        }
        MESSAGE("step " << step << ": " << found << " of " << n
                        << " joints visible, largest error of an uncovered one " << worst << " px");
        CHECK(found >= n * 3 / 4);
    }
}
