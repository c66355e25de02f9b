#version 330 core
// Darkens the ground by up to 45% towards the centre (blend: dst * (1 - alpha)).
in vec2 v_local;
out vec4 frag_colour;

void main() {
    float d = dot(v_local, v_local);
    frag_colour = vec4(0.0, 0.0, 0.0, 0.45 * (1.0 - smoothstep(0.04, 1.0, d)));
}
