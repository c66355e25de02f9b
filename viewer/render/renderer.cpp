#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "core/text_scanner.h"
#include "render/gl_api.h"

namespace tdbn::viewer {
namespace {

unsigned compile(GLenum type, const std::string& source, const std::string& name,
                 std::string& error) {
    const unsigned s = glCreateShader(type);
    const char* src = source.c_str();
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        error = name + ": " + log;
        glDeleteShader(s);
        return 0;
    }
    return s;
}

unsigned program_from(const std::string& dir, const std::string& stem, std::string& error) {
    const auto vs = file_read_all(dir + "/" + stem + ".vert"),
               fs = file_read_all(dir + "/" + stem + ".frag");
    if (!vs || !fs) {
        error = (vs ? fs : vs).error().message + " (use --shaders DIR)";
        return 0;
    }
    const unsigned v = compile(GL_VERTEX_SHADER, vs.value(), stem + ".vert", error);
    const unsigned f = v ? compile(GL_FRAGMENT_SHADER, fs.value(), stem + ".frag", error) : 0;
    unsigned p = 0;
    if (v && f) {
        p = glCreateProgram();
        glAttachShader(p, v);
        glAttachShader(p, f);
        glLinkProgram(p);
        GLint ok = 0;
        glGetProgramiv(p, GL_LINK_STATUS, &ok);
        if (!ok) {
            char log[2048];
            glGetProgramInfoLog(p, sizeof log, nullptr, log);
            error = stem + " program: " + log;
            glDeleteProgram(p);
            p = 0;
        }
    }
    if (v) glDeleteShader(v);
    if (f) glDeleteShader(f);
    return p;
}

// Runs draw() once per rectangle with the scissor box on it, then leaves the scissor test as it
// was.
template <class Draw>
void for_each_scissor(const std::vector<PixelRect>& rects, Draw draw) {
    const GLboolean scissored = glIsEnabled(GL_SCISSOR_TEST);
    glEnable(GL_SCISSOR_TEST);
    for (const PixelRect& r : rects) {
        glScissor(r.x, r.y, r.width, r.height);
        draw();
    }
    if (!scissored) glDisable(GL_SCISSOR_TEST);
}

}  // namespace

bool Renderer::init(const std::string& dir, std::string& error) {
    body_program_ = program_from(dir, "body", error);
    if (!body_program_) return false;
    ground_program_ = program_from(dir, "ground", error);
    if (!ground_program_) return false;
    joint_program_ = program_from(dir, "joints", error);
    if (!joint_program_) return false;
    shadow_program_ = program_from(dir, "shadow", error);
    if (!shadow_program_) return false;
    find_uniforms();
    // The ground (100 m square) and the unit square for shadows, in one buffer.
    const float quads[] = {-50, -50, 50, -50, 50, 50, -50, -50, 50, 50, -50, 50,
                           -1,  -1,  1,  -1,  1,  1,  -1,  -1,  1,  1,  -1,  1};
    glGenVertexArrays(1, &ground_vao_);
    glGenBuffers(1, &ground_vbo_);
    glBindVertexArray(ground_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, ground_vbo_);
    glBufferData(GL_ARRAY_BUFFER, sizeof quads, quads, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 8, nullptr);
    glBindVertexArray(0);
    return true;
}

void Renderer::find_uniforms() {
    const auto at = [](unsigned program, const char* name) {
        return glGetUniformLocation(program, name);
    };
    body_ = {at(body_program_, "u_view_projection"),
             at(body_program_, "u_skin"),
             at(body_program_, "u_offset"),
             at(body_program_, "u_colour"),
             at(body_program_, "u_light_dir"),
             at(body_program_, "u_eye"),
             at(body_program_, "u_alpha")};
    ground_ = {at(ground_program_, "u_view_projection"), at(ground_program_, "u_ground_y"),
               at(ground_program_, "u_eye"), at(ground_program_, "u_ground_scale")};
    joint_ = {at(joint_program_, "u_view_projection"), at(joint_program_, "u_skin"),
              at(joint_program_, "u_offset"),          at(joint_program_, "u_colour"),
              at(joint_program_, "u_point_size"),      at(joint_program_, "u_id_colours")};
    shadow_ = {at(shadow_program_, "u_view_projection"), at(shadow_program_, "u_ground_y"),
               at(shadow_program_, "u_shadow")};
}

void Renderer::shutdown() {
    if (ground_vbo_) glDeleteBuffers(1, &ground_vbo_);
    if (ground_vao_) glDeleteVertexArrays(1, &ground_vao_);
    if (body_program_) glDeleteProgram(body_program_);
    if (ground_program_) glDeleteProgram(ground_program_);
    if (joint_program_) glDeleteProgram(joint_program_);
    if (shadow_program_) glDeleteProgram(shadow_program_);
    ground_vbo_ = ground_vao_ = body_program_ = ground_program_ = joint_program_ = shadow_program_ =
        0;
}

GpuMesh Renderer::upload(const BodyMesh& m) {
    GpuMesh g;
    glGenVertexArrays(1, &g.vao);
    glGenBuffers(1, &g.vbo);
    glGenBuffers(1, &g.ebo);
    glBindVertexArray(g.vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertices.size() * sizeof(BodyVertex)),
                 m.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.indices.size() * 4),
                 m.indices.data(), GL_STATIC_DRAW);
    for (GLuint a = 0; a < 4; ++a) {
        glEnableVertexAttribArray(a);
        glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, sizeof(BodyVertex),
                              reinterpret_cast<const void*>(static_cast<std::size_t>(12 * a)));
    }
    glBindVertexArray(0);
    g.index_count = static_cast<int>(m.indices.size());
    return g;
}

GpuMesh Renderer::upload_joints(const std::vector<Vec3>& rest) {
    std::vector<float> points;
    for (std::size_t j = 0; j < rest.size(); ++j)
        points.insert(points.end(),
                      {static_cast<float>(rest[j].x()), static_cast<float>(rest[j].y()),
                       static_cast<float>(rest[j].z()), static_cast<float>(j)});
    GpuMesh g;
    glGenVertexArrays(1, &g.vao);
    glGenBuffers(1, &g.vbo);
    glBindVertexArray(g.vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(points.size() * sizeof(float)),
                 points.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 16, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, 16,
                          reinterpret_cast<const void*>(std::size_t{12}));
    glBindVertexArray(0);
    g.index_count = static_cast<int>(rest.size());
    return g;
}

void Renderer::release(GpuMesh& g) {
    if (g.ebo) glDeleteBuffers(1, &g.ebo);
    if (g.vbo) glDeleteBuffers(1, &g.vbo);
    if (g.vao) glDeleteVertexArrays(1, &g.vao);
    g = GpuMesh{};
}

void Renderer::begin(int w, int h, const glm::mat4& vp, const glm::vec3& eye) {
    glDisable(GL_SCISSOR_TEST);
    begin_tile(0, 0, w, h, vp, eye);
}

void Renderer::begin_tile(int x, int y, int w, int h, const glm::mat4& vp, const glm::vec3& eye) {
    view_projection_ = vp;
    eye_ = eye;
    glViewport(x, y, w, h);
    glScissor(x, y, w, h);
    glClearColor(0.86f, 0.88f, 0.91f, 1.0f);
    if (x != 0 || y != 0) glEnable(GL_SCISSOR_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_BLEND);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
}

void uncovered_rects(int w, int h, const std::vector<std::array<float, 4>>& covered,
                     std::vector<PixelRect>& out) {
    out.clear();
    // Vertical strips between the rectangles' edges; in each, the spans no rectangle covers.
    std::array<int, 2 * 16 + 2> xs{};
    std::size_t nx = 0;
    const auto pixel = [](float v, int hi) {
        return std::clamp(static_cast<int>(std::lround(v)), 0, hi);
    };
    xs[nx++] = 0;
    xs[nx++] = w;
    for (const auto& r : covered)
        if (nx + 2 <= xs.size()) {
            xs[nx++] = pixel(r[0], w);
            xs[nx++] = pixel(r[2], w);
        }
    std::sort(xs.begin(), xs.begin() + static_cast<std::ptrdiff_t>(nx));
    for (std::size_t i = 0; i + 1 < nx; ++i) {
        const int a = xs[i], b = xs[i + 1];
        if (b <= a) continue;
        std::array<std::pair<int, int>, 16> spans{};
        std::size_t ns = 0;
        for (const auto& r : covered)
            if (pixel(r[0], w) <= a && pixel(r[2], w) >= b && ns < spans.size())
                spans[ns++] = {pixel(r[1], h), pixel(r[3], h)};
        std::sort(spans.begin(), spans.begin() + static_cast<std::ptrdiff_t>(ns));
        int top = 0;  // from the top of the image down
        const auto emit = [&](int y0, int y1) {
            if (y1 > y0) out.push_back({a, h - y1, b - a, y1 - y0});
        };
        for (std::size_t k = 0; k < ns; ++k) {
            emit(top, spans[k].first);
            top = std::max(top, spans[k].second);
        }
        emit(top, h);
    }
}

void Renderer::draw_ground(float y, const std::vector<Shadow>& shadows) {
    draw_ground(y, shadows, {});
}

void Renderer::draw_ground(float y, const std::vector<Shadow>& shadows,
                           const std::vector<PixelRect>& visible) {
    glDisable(GL_CULL_FACE);
    glUseProgram(ground_program_);
    glUniformMatrix4fv(ground_.view_projection, 1, GL_FALSE, glm::value_ptr(view_projection_));
    glUniform1f(ground_.ground_y, y);
    glUniform3fv(ground_.eye, 1, glm::value_ptr(eye_));
    glUniform1f(ground_.scale, ground_reach(eye_.y - y) / 50.0f);  // of the 100 m square
    glBindVertexArray(ground_vao_);
    if (visible.empty()) {
        glDrawArrays(GL_TRIANGLES, 0, 6);
    } else {
        for_each_scissor(visible, [] { glDrawArrays(GL_TRIANGLES, 0, 6); });
    }
    // Shadows: small quads just above the ground, multiplying it by (1 - alpha).
    glUseProgram(shadow_program_);
    glUniformMatrix4fv(shadow_.view_projection, 1, GL_FALSE, glm::value_ptr(view_projection_));
    glUniform1f(shadow_.ground_y, y);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (const Shadow& s : shadows) {
        glUniform3f(shadow_.shadow, s.x, s.z, s.radius);
        glDrawArrays(GL_TRIANGLES, 6, 6);
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glBindVertexArray(0);
    glEnable(GL_CULL_FACE);
}

void Renderer::fill_rects(const std::vector<PixelRect>& rects, const glm::vec3& colour) {
    if (rects.empty()) return;
    glClearColor(colour.r, colour.g, colour.b, 1.0f);
    for_each_scissor(rects, [] { glClear(GL_COLOR_BUFFER_BIT); });
}

void Renderer::draw_character(const CharacterDraw& c) {
    glUseProgram(body_program_);
    glUniformMatrix4fv(body_.view_projection, 1, GL_FALSE, glm::value_ptr(view_projection_));
    glUniformMatrix4fv(body_.skin, std::min(c.joint_count, 64), GL_FALSE, c.skin);
    glUniform3fv(body_.offset, 1, glm::value_ptr(c.offset));
    glUniform3fv(body_.colour, 1, glm::value_ptr(c.colour));
    const glm::vec3 light = glm::normalize(glm::vec3(0.4f, 0.9f, 0.5f));
    glUniform3fv(body_.light_dir, 1, glm::value_ptr(light));
    glUniform3fv(body_.eye, 1, glm::value_ptr(eye_));
    const bool translucent = c.alpha < 1.0f;
    glBindVertexArray(c.mesh->vao);
    if (translucent) {
        // Only its nearest surface shows: its depth first (drawn fully transparent), then its
        // colour where the depth is that surface's.
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glUniform1f(body_.alpha, 0.0f);
        glDrawElements(GL_TRIANGLES, c.mesh->index_count, GL_UNSIGNED_INT, nullptr);
        glDepthMask(GL_FALSE);
    }
    glUniform1f(body_.alpha, c.alpha);
    glDrawElements(GL_TRIANGLES, c.mesh->index_count, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    if (translucent) {
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
    }
}

void Renderer::draw_joints(const CharacterDraw& c, const GpuMesh& joints, JointMarkers mode) {
    if (mode == JointMarkers::kOff) return;
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glUseProgram(joint_program_);
    glUniformMatrix4fv(joint_.view_projection, 1, GL_FALSE, glm::value_ptr(view_projection_));
    glUniformMatrix4fv(joint_.skin, std::min(c.joint_count, 64), GL_FALSE, c.skin);
    glUniform3fv(joint_.offset, 1, glm::value_ptr(c.offset));
    const glm::vec3 dark(0.12f, 0.12f, 0.14f);
    glUniform3fv(joint_.colour, 1, glm::value_ptr(dark));
    glUniform1f(joint_.point_size, mode == JointMarkers::kIds ? 3.0f : 6.0f);
    glUniform1i(joint_.id_colours, mode == JointMarkers::kIds ? 1 : 0);
    glBindVertexArray(joints.vao);
    glDrawArrays(GL_POINTS, 0, joints.index_count);
    glBindVertexArray(0);
    glEnable(GL_DEPTH_TEST);
}

void Renderer::use_nearest_filtering(unsigned texture) {
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void Renderer::flush() { glFlush(); }

void Renderer::finish() { glFinish(); }

void Renderer::read_pixels(int w, int h, std::vector<unsigned char>& rgb) {
    const std::size_t row = static_cast<std::size_t>(w) * 3;
    rgb.resize(row * static_cast<std::size_t>(h));
    row_.resize(row);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    // glReadPixels is bottom-up; images are top-down.
    for (int y = 0; y < h / 2; ++y) {
        unsigned char* a = &rgb[static_cast<std::size_t>(y) * row];
        unsigned char* b = &rgb[static_cast<std::size_t>(h - 1 - y) * row];
        std::copy_n(a, row, row_.data());
        std::copy_n(b, row, a);
        std::copy_n(row_.data(), row, b);
    }
}

}  // namespace tdbn::viewer
