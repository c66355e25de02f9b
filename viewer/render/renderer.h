#pragma once
// Draws the scene with OpenGL 3.3 core: skinned bodies and the ground. Knows GL, not GLFW or
// ImGui. Shaders are read from files in `shader_dir` (shaders/ of the source tree).

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/body_mesh.h"

namespace tdbn::viewer {

// GPU copy of one body mesh.
struct GpuMesh {
    unsigned vao = 0, vbo = 0, ebo = 0;
    int index_count = 0;
};

struct CharacterDraw {
    const GpuMesh* mesh = nullptr;
    const float* skin = nullptr;  // 16 floats per joint
    int joint_count = 0;
    glm::vec3 colour{0.8f};
    glm::vec3 offset{0.0f};
};

struct Shadow {
    float x, z, radius;
};

class Renderer {
public:
    // Compiles the shaders and builds the ground; false with `error` set on failure.
    bool init(const std::string& shader_dir, std::string& error);
    void shutdown();
    GpuMesh upload(const BodyMesh& mesh);
    void release(GpuMesh& mesh);
    // Clears and sets the camera for the frame.
    void begin(int width, int height, const glm::mat4& view_projection, const glm::vec3& eye);
    void draw_ground(float y, const std::vector<Shadow>& shadows);
    void draw_character(const CharacterDraw& c);
    // RGB pixels of the framebuffer, top row first.
    void read_pixels(int width, int height, std::vector<unsigned char>& rgb);

private:
    unsigned body_program_ = 0, ground_program_ = 0;
    unsigned ground_vao_ = 0, ground_vbo_ = 0;
    glm::mat4 view_projection_{1.0f};
    glm::vec3 eye_{0.0f};
};

}  // namespace tdbn::viewer
