#version 330 core
// A large ground quad at height u_ground_y.
layout(location = 0) in vec2 in_xz;
uniform mat4 u_view_projection;
uniform float u_ground_y;
out vec3 v_world;

void main() {
    v_world = vec3(in_xz.x, u_ground_y, in_xz.y);
    gl_Position = u_view_projection * vec4(v_world, 1.0);
}
