#version 330 core
// A large ground quad at height u_ground_y, centred under the eye wherever the camera follows
// the characters and scaled by u_ground_scale as the eye rises (render/renderer.h,
// ground_reach): the floor has no edge (the pattern is the world's, ground.frag fades it out
// with distance long before the quad ends).
layout(location = 0) in vec2 in_xz;
uniform mat4 u_view_projection;
uniform float u_ground_y;
uniform vec3 u_eye;
uniform float u_ground_scale;
out vec3 v_world;

void main() {
    v_world = vec3(in_xz.x * u_ground_scale + u_eye.x, u_ground_y, in_xz.y * u_ground_scale + u_eye.z);
    gl_Position = u_view_projection * vec4(v_world, 1.0);
}
