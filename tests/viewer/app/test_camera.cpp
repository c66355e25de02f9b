// The orbit camera (app/camera.h): a body framed from the rig's root down, not a BVH's static
// root; above the floor and within the scene.
#include <doctest/doctest.h>

#include <string>

#include "app/camera.h"
#include "mocap/bvh_io.h"
#include "test_support.h"

using namespace tdbn::viewer;

TEST_CASE("the camera frames a body from the rig's root down, not a BVH's static root") {
    // A static root above the hips (as in the Bandai Namco files): the body has walked 7 m away
    // from it; what the camera frames is the body alone.
    const std::string text =
        "HIERARCHY\nROOT Root\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
        "  JOINT Hips\n  {\n    OFFSET 0 90 0\n"
        "    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
        "    JOINT Spine\n    {\n      OFFSET 0 10 0\n      CHANNELS 3 Zrotation Xrotation "
        "Yrotation\n      End Site\n      {\n        OFFSET 0 10 0\n      }\n    }\n  }\n}\n"
        "MOTION\nFrames: 1\nFrame Time: 0.033333\n0 0 0 0 90 0 0 0 0 0 0 0\n";
    auto bvh = tdbn::bvh_parse(text, "static_root.bvh");
    REQUIRE(bvh.ok());
    const tdbn::Skeleton& s = bvh.value().skeleton;
    REQUIRE(s.joint_count() == 3);
    using tdbn::Vec3;
    const std::vector<Vec3> positions = {Vec3(0, 0, 0), Vec3(5, 0.9, 5), Vec3(5, 1.0, 5)};
    Bounds box{glm::vec3(1e9f), glm::vec3(-1e9f)};
    bounds_add_body(box, s, positions, glm::vec3(0.0f));
    CHECK(box.lo.x > 4.0f);  // the static root at the origin is not in the box
    CHECK(box.lo.z > 4.0f);
    CHECK(box.hi.x == doctest::Approx(5.4f));   // the stride's room about the hips
    CHECK(box.hi.y == doctest::Approx(1.45f));  // the head's and label's room above the spine
    // On a skeleton whose root is the pelvis every joint counts.
    Bounds all{glm::vec3(1e9f), glm::vec3(-1e9f)};
    bounds_add_body(all, s, {Vec3(5, 0.9, 5), Vec3(5, 0.9, 5), Vec3(5, 1.0, 5)},
                    glm::vec3(0.0f, 0.0f, 1.0f));
    CHECK(all.lo.z == doctest::Approx(5.5f));
}

TEST_CASE("the camera stays above the floor and within the scene, and frames what it is given") {
    OrbitCamera camera;
    camera.set_floor(0.0f);
    const Bounds box{{-2.0f, 0.0f, -0.6f}, {2.0f, 2.0f, 0.6f}};
    const ViewRegion region{0.25f, 0.0f, 0.75f, 1.0f};
    camera.frame(box, region, 1280, 720, true);
    // Every corner of the box projects inside the region.
    glm::vec3 eye;
    const glm::mat4 vp = camera.view_projection(1280, 720, eye);
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 p((c & 1) ? box.hi.x : box.lo.x, (c & 2) ? box.hi.y : box.lo.y,
                          (c & 4) ? box.hi.z : box.lo.z);
        glm::vec2 at;
        REQUIRE(project_to_pixels(vp, p, 1280, 720, at));
        CHECK(at.x >= 0.25f * 1280 - 0.5f);
        CHECK(at.x <= 0.75f * 1280 + 0.5f);
        CHECK(at.y >= -0.5f);
        CHECK(at.y <= 720.5f);
    }
    const double framed = camera.distance();
    camera.orbit(0, -1e5);  // drag far down
    CHECK(camera.pitch() == doctest::Approx(OrbitCamera::kMinPitch));
    camera.view_projection(1280, 720, eye);
    CHECK(eye.y > 0.2f);
    camera.zoom(-500);  // far out
    CHECK(camera.distance() <= OrbitCamera::kMaxZoom * framed + 1e-6);
    camera.zoom(1000);  // far in
    CHECK(camera.distance() >= OrbitCamera::kMinZoom * framed - 1e-6);
    camera.pan(1e6, 1e6);  // far away and down
    CHECK(glm::length(glm::vec2(camera.aim().x, camera.aim().z) -
                      glm::vec2(box.centre().x, box.centre().z)) <=
          0.5f * glm::length(box.hi - box.lo) + 1e-3f);
    CHECK(camera.aim().y >= 0.2f - 1e-4f);
    camera.view_projection(1280, 720, eye);
    CHECK(eye.y > 0.2f);
}
