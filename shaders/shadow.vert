#version 330 core
// A soft contact shadow: a square of side 2 * radius lying on the ground under a character.
layout(location = 0) in vec2 in_xz;  // the unit square [-1, 1]^2
uniform mat4 u_view_projection;
uniform float u_ground_y;
uniform vec3 u_shadow;  // x, z, radius
out vec2 v_local;

void main() {
    v_local = in_xz;
    vec3 world = vec3(u_shadow.x + in_xz.x * u_shadow.z, u_ground_y + 0.002, u_shadow.y + in_xz.y * u_shadow.z);
    gl_Position = u_view_projection * vec4(world, 1.0);
}
