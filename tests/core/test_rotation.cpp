#include <doctest/doctest.h>

#include <array>
#include <random>

#include "core/rotation.h"

using namespace tdbn;

TEST_CASE("axis_rotation turns x into y about z by +90 degrees") {
    const Vec3 v = axis_rotation(2, 90.0) * Vec3::UnitX();
    CHECK(v.isApprox(Vec3::UnitY(), 1e-12));
    CHECK((axis_rotation(0, 90.0) * Vec3::UnitY()).isApprox(Vec3::UnitZ(), 1e-12));
    CHECK((axis_rotation(1, 90.0) * Vec3::UnitZ()).isApprox(Vec3::UnitX(), 1e-12));
}

TEST_CASE("euler_from_matrix inverts euler_to_matrix for all six orders") {
    const std::array<std::array<int, 3>, 6> orders = {
        {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> outer(-179.0, 179.0), middle(-89.0, 89.0);
    for (const auto& order : orders) {
        for (int trial = 0; trial < 200; ++trial) {
            const Vec3 angles(outer(rng), middle(rng), outer(rng));
            const Mat3 r = euler_to_matrix(order, angles);
            const Vec3 back = euler_from_matrix(order, r);
            CHECK((back - angles).cwiseAbs().maxCoeff() < 1e-9);
        }
        // Gimbal lock: the decomposition must still reproduce the matrix.
        const Mat3 locked = euler_to_matrix(order, Vec3(30.0, 90.0, 20.0));
        CHECK(euler_to_matrix(order, euler_from_matrix(order, locked)).isApprox(locked, 1e-9));
        const Mat3 locked_neg = euler_to_matrix(order, Vec3(-50.0, -90.0, 10.0));
        CHECK(euler_to_matrix(order, euler_from_matrix(order, locked_neg))
                  .isApprox(locked_neg, 1e-9));
    }
}

TEST_CASE("angle_unwrap_near picks the representative closest to the reference") {
    CHECK(angle_unwrap_near(-179.0, 179.0) == doctest::Approx(181.0));
    CHECK(angle_unwrap_near(10.0, 0.0) == doctest::Approx(10.0));
    CHECK(angle_unwrap_near(350.0, 0.0) == doctest::Approx(-10.0));
}

TEST_CASE("euler_nearest returns the same rotation, on the branch next to the reference") {
    const std::array<std::array<int, 3>, 6> orders = {
        {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    for (const auto& order : orders) {
        // A yaw past 90 degrees: euler_from_matrix gives the other branch (middle angle <= 90).
        const Vec3 wanted(3.0, 120.0, -4.0);
        const Mat3 r = euler_to_matrix(order, wanted);
        const Vec3 raw = euler_from_matrix(order, r);
        CHECK(std::abs(raw[1]) <= 90.0);
        const Vec3 near = euler_nearest(raw, Vec3(0.0, 115.0, 0.0));
        CHECK(euler_to_matrix(order, near).isApprox(r, 1e-9));
        CHECK((near - wanted).cwiseAbs().maxCoeff() < 1e-9);
        // Near a reference on the first branch it keeps that branch.
        CHECK((euler_nearest(raw, raw + Vec3(1, 1, 1)) - raw).cwiseAbs().maxCoeff() < 1e-9);
    }
}
