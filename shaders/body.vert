#version 330 core
// Skinned body: each vertex follows up to three joints, weighted (linear blend skinning).
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec3 in_joints;
layout(location = 3) in vec3 in_weights;

uniform mat4 u_view_projection;
uniform mat4 u_skin[64];
uniform vec3 u_offset;  // where this character stands (side-by-side mode)

out vec3 v_normal;
out vec3 v_world;

void main() {
    mat4 skin = in_weights.x * u_skin[int(in_joints.x)] + in_weights.y * u_skin[int(in_joints.y)] +
                in_weights.z * u_skin[int(in_joints.z)];
    vec4 world = skin * vec4(in_position, 1.0);
    world.xyz += u_offset;
    v_world = world.xyz;
    v_normal = normalize(mat3(skin) * in_normal);
    gl_Position = u_view_projection * world;
}
