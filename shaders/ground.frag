#version 330 core
// Checkerboard with half-metre squares, fine grid lines, distance fade, and a soft contact
// shadow under each character (u_shadows: x, z, radius).
in vec3 v_world;
uniform vec3 u_eye;
uniform int u_shadow_count;
uniform vec3 u_shadows[8];
out vec4 frag_colour;

void main() {
    vec2 p = v_world.xz;
    vec2 cell = floor(p / 0.5);
    float checker = mod(cell.x + cell.y, 2.0);
    vec3 c = mix(vec3(0.78, 0.80, 0.83), vec3(0.70, 0.72, 0.76), checker);
    vec2 g = abs(fract(p) - 0.5);
    float line = 1.0 - smoothstep(0.0, 0.015, 0.5 - max(g.x, g.y));
    c = mix(c, vec3(0.55, 0.57, 0.62), line * 0.6);
    float shadow = 0.0;
    for (int i = 0; i < u_shadow_count; ++i) {
        float d = length(p - u_shadows[i].xy) / u_shadows[i].z;
        shadow = max(shadow, 0.55 * (1.0 - smoothstep(0.2, 1.0, d)));
    }
    c *= 1.0 - shadow;
    float fade = smoothstep(6.0, 22.0, length(v_world - u_eye));
    c = mix(c, vec3(0.86, 0.88, 0.91), fade);
    frag_colour = vec4(pow(c, vec3(1.0 / 2.2)), 1.0);
}
