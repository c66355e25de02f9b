#version 330 core
// Checkerboard with half-metre squares, metre grid lines, distance fade, and a soft contact
// shadow under each character (u_shadows: x, z, radius). Kept cheap: it covers most pixels and
// software renderers pay per fragment. Colours are display-referred (no gamma step).
in vec3 v_world;
uniform vec3 u_eye;
uniform int u_shadow_count;
uniform vec3 u_shadows[8];
out vec4 frag_colour;

void main() {
    vec2 p = v_world.xz;
    vec2 cell = floor(p * 2.0);
    float checker = mod(cell.x + cell.y, 2.0);
    vec3 c = mix(vec3(0.90, 0.91, 0.93), vec3(0.85, 0.86, 0.89), checker);
    vec2 g = abs(fract(p) - 0.5);
    c = mix(c, vec3(0.76, 0.78, 0.82), step(0.488, max(g.x, g.y)));
    float shadow = 0.0;
    for (int i = 0; i < u_shadow_count; ++i) {
        vec2 d = (p - u_shadows[i].xy) / u_shadows[i].z;
        shadow = max(shadow, 0.45 * (1.0 - smoothstep(0.04, 1.0, dot(d, d))));
    }
    vec3 e = v_world - u_eye;
    float fade = clamp((dot(e, e) - 36.0) / 450.0, 0.0, 1.0);
    frag_colour = vec4(mix(c * (1.0 - shadow), vec3(0.93, 0.94, 0.95), fade), 1.0);
}
