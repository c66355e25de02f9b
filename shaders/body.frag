#version 330 core
// Body shading: a key light, a fill from the sky and a little rim, over the character colour.
in vec3 v_normal;
in vec3 v_world;
uniform vec3 u_colour;
uniform vec3 u_light_dir;   // towards the light
uniform vec3 u_eye;
out vec4 frag_colour;

void main() {
    vec3 n = normalize(v_normal);
    float key = max(dot(n, u_light_dir), 0.0);
    float sky = 0.5 + 0.5 * n.y;
    float rim = pow(1.0 - max(dot(n, normalize(u_eye - v_world)), 0.0), 3.0);
    vec3 c = u_colour * (0.25 + 0.6 * key + 0.25 * sky) + vec3(0.15) * rim;
    frag_colour = vec4(pow(c, vec3(1.0 / 2.2)), 1.0);
}
