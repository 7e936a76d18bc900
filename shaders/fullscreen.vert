// One triangle covering the viewport, at depth 0 (the far end of reversed-Z), so that a
// depth test of GL_LESS against the G-buffer depth lets only pixels with geometry through.
void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
