#version 330 core
// Checkerboard with half-metre squares, metre grid lines and a distance fade. Kept cheap: it
// covers most pixels and software renderers pay per fragment (the contact shadows are separate
// small quads, shadow.vert/frag). Colours are display-referred (no gamma step).
in vec3 v_world;
uniform vec3 u_eye;
out vec4 frag_colour;

void main() {
    vec2 p = v_world.xz;
    vec2 cell = floor(p * 2.0);
    float checker = mod(cell.x + cell.y, 2.0);
    vec3 c = mix(vec3(0.90, 0.91, 0.93), vec3(0.85, 0.86, 0.89), checker);
    vec2 g = abs(fract(p) - 0.5);
    c = mix(c, vec3(0.76, 0.78, 0.82), step(0.488, max(g.x, g.y)));
    vec3 e = v_world - u_eye;
    float fade = clamp((dot(e, e) - 36.0) / 450.0, 0.0, 1.0);
    frag_colour = vec4(mix(c, vec3(0.93, 0.94, 0.95), fade), 1.0);
}
