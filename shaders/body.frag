#version 330 core
// Body shading: a key light, a fill from the sky and a little rim, over the character colour
// (display-referred colours, no gamma step: cheap on software renderers).
in vec3 v_normal;
in vec3 v_world;
uniform vec3 u_colour;
uniform vec3 u_light_dir;   // towards the light
uniform vec3 u_eye;
uniform float u_alpha;      // 1 opaque; less for a translucent body (blended by the renderer)
out vec4 frag_colour;

void main() {
    vec3 n = normalize(v_normal);
    float key = max(dot(n, u_light_dir), 0.0);
    float sky = 0.5 + 0.5 * n.y;
    float facing = max(dot(n, normalize(u_eye - v_world)), 0.0);
    float rim = (1.0 - facing) * (1.0 - facing);
    vec3 c = u_colour * (0.35 + 0.55 * key + 0.3 * sky) + vec3(0.12) * rim;
    frag_colour = vec4(min(c, vec3(1.0)), u_alpha);
}
