#version 330 core
// Joint markers: each joint's rest position moved by its own skin matrix (S_j p_rest_j = p_j),
// drawn as a square point. With u_id_colours the red channel encodes the joint (j + 1) / 255,
// so tests can find every joint in the image.
layout(location = 0) in vec3 in_position;
layout(location = 1) in float in_joint;

uniform mat4 u_view_projection;
uniform mat4 u_skin[64];
uniform vec3 u_offset;
uniform vec3 u_colour;
uniform float u_point_size;
uniform int u_id_colours;

flat out vec3 v_colour;

void main() {
    int j = int(in_joint + 0.5);
    vec4 world = u_skin[j] * vec4(in_position, 1.0);
    world.xyz += u_offset;
    gl_Position = u_view_projection * world;
    gl_PointSize = u_point_size;
    v_colour = u_id_colours == 1 ? vec3(float(j + 1) / 255.0, 0.0, 1.0) : u_colour;
}
