#pragma once
// Draws the scene with OpenGL 3.3 core: skinned bodies and the ground. Knows GL, not GLFW or
// ImGui. Shaders are read from files in `shader_dir` (shaders/ of the source tree).

#include <algorithm>
#include <array>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "render/body_mesh.h"

namespace tdbn::viewer {

// GPU copy of one body mesh (or of a skeleton's joint markers: index_count points, no ebo).
struct GpuMesh {
    unsigned vao = 0, vbo = 0, ebo = 0;
    int index_count = 0;
};

// How joints are marked on top of the bodies.
enum class JointMarkers { kOff, kDots, kIds };

struct CharacterDraw {
    const GpuMesh* mesh = nullptr;
    const float* skin = nullptr;  // 16 floats per joint
    int joint_count = 0;
    glm::vec3 colour{0.8f};
    glm::vec3 offset{0.0f};
    float alpha = 1.0f;  // below 1: translucent, blended over what is drawn before it
};

// An engine vector (metres) as the renderer takes it.
inline glm::vec3 to_glm(const Vec3& p) {
    return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
}

// A body to draw opaque where it is: `mesh` skinned by `skin` (16 floats per joint), in `colour`.
inline CharacterDraw body_draw(const GpuMesh& mesh, const std::vector<float>& skin,
                               const std::array<float, 3>& colour) {
    CharacterDraw d;
    d.mesh = &mesh;
    d.skin = skin.data();
    d.joint_count = static_cast<int>(skin.size() / 16);
    d.colour = glm::vec3(colour[0], colour[1], colour[2]);
    return d;
}

struct Shadow {
    float x, z, radius;
};

// A rectangle of the framebuffer in pixels, (x, y) its bottom left.
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
};

// The parts of a width x height image outside every rectangle of `covered` (pixels from the top
// left, x0 < x1, y0 < y1), as rectangles for the scissor, written into `out` (cleared first).
void uncovered_rects(int width, int height, const std::vector<std::array<float, 4>>& covered,
                     std::vector<PixelRect>& out);

// How far the ground reaches around the point under the eye (metres), for an eye `height` metres
// above it: 50 m, further as the eye rises above 4 m, so that the floor meets the horizon
// pulled back at any zoom. The camera's far plane is 4 times this.
inline float ground_reach(float height) { return 50.0f * std::max(1.0f, height / 4.0f); }

class Renderer {
  public:
    // Compiles the shaders and builds the ground; false with `error` set on failure.
    bool init(const std::string& shader_dir, std::string& error);
    void shutdown();
    GpuMesh upload(const BodyMesh& mesh);
    // One point per joint at its rest position (metres), for draw_joints.
    GpuMesh upload_joints(const std::vector<Vec3>& rest);
    void release(GpuMesh& mesh);
    // Clears and sets the camera for the frame.
    void begin(int width, int height, const glm::mat4& view_projection, const glm::vec3& eye);
    // Clears and draws into the rectangle (x, y from the bottom left) of a larger framebuffer.
    void begin_tile(int x, int y, int width, int height, const glm::mat4& view_projection,
                    const glm::vec3& eye);
    void draw_ground(float y, const std::vector<Shadow>& shadows);
    // The ground only inside `visible` (scissored): what opaque panels hide is not shaded, which
    // a software renderer would pay for pixel by pixel. Empty: everywhere.
    void draw_ground(float y, const std::vector<Shadow>& shadows,
                     const std::vector<PixelRect>& visible);
    // Fills each rectangle with `colour` (a scissored clear: no shading, no blending).
    void fill_rects(const std::vector<PixelRect>& rects, const glm::vec3& colour);
    void draw_character(const CharacterDraw& c);
    // Markers on every joint, drawn over everything: dark dots, or (kIds) colour (j + 1, 0, 255)
    // for joint j, 3 pixels square, for image tests.
    void draw_joints(const CharacterDraw& c, const GpuMesh& joints, JointMarkers mode);
    // Samples `texture` (a GL texture name) with nearest filtering. For a texture drawn one texel
    // to a pixel, as ImGui's font atlas is, the pixels are those of linear filtering, and a
    // software renderer fetches one texel per pixel rather than four.
    void use_nearest_filtering(unsigned texture);
    // Starts drawing what was asked so far (glFlush): a software renderer then rasterises the
    // scene on its threads while the CPU goes on with the panels.
    void flush();
    // Waits until everything drawn so far is in the framebuffer (glFinish).
    void finish();
    // RGB pixels of the framebuffer, top row first, into `rgb` (resized to width * height * 3).
    void read_pixels(int width, int height, std::vector<unsigned char>& rgb);

  private:
    // Uniform locations, looked up once after linking (not by name at every draw).
    struct BodyUniforms {
        int view_projection = -1, skin = -1, offset = -1, colour = -1, light_dir = -1, eye = -1,
            alpha = -1;
    };
    struct GroundUniforms {
        int view_projection = -1, ground_y = -1, eye = -1, scale = -1;
    };
    struct JointUniforms {
        int view_projection = -1, skin = -1, offset = -1, colour = -1, point_size = -1,
            id_colours = -1;
    };
    struct ShadowUniforms {
        int view_projection = -1, ground_y = -1, shadow = -1;
    };
    void find_uniforms();

    unsigned body_program_ = 0, ground_program_ = 0, joint_program_ = 0, shadow_program_ = 0;
    BodyUniforms body_{};
    GroundUniforms ground_{};
    JointUniforms joint_{};
    ShadowUniforms shadow_{};
    std::vector<unsigned char> row_;
    unsigned ground_vao_ = 0, ground_vbo_ = 0;
    glm::mat4 view_projection_{1.0f};
    glm::vec3 eye_{0.0f};
};

}  // namespace tdbn::viewer
