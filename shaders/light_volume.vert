// Strategy volumes: each instance is one light's proxy (engine/lighting/light_volumes.h), a
// unit sphere or cone mesh moved into view space by its model matrix, or, for a light without
// bounds, a triangle covering the viewport at depth 0 (the far end of reversed-Z).
#include "common/bindings.glsl"
#include "common/scene_data.glsl"

struct VolumeInstance {
    mat4 model;   // unit proxy -> view space
    uvec4 light;  // x: index into the light table (lightAt)
};
layout(std430, binding = GBR_BINDING_VOLUME_VERTICES) readonly buffer VolumeVertices {
    vec4 u_volume_vertices[];  // the unit sphere's triangles, then the unit cone's
};
layout(std430, binding = GBR_BINDING_VOLUME_INSTANCES) readonly buffer VolumeInstances {
    VolumeInstance u_volumes[];
};

uniform uint u_first_vertex;    // the proxy's first vertex in u_volume_vertices
uniform uint u_first_instance;  // the draw's first instance in u_volumes
uniform int u_everywhere;       // 1: a fullscreen triangle per instance

flat out uint v_light;

void main() {
    VolumeInstance volume = u_volumes[u_first_instance + uint(gl_InstanceID)];
    v_light = volume.light.x;
    if (u_everywhere == 1) {
        vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
        gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
        return;
    }
    vec3 unit = u_volume_vertices[u_first_vertex + uint(gl_VertexID)].xyz;
    gl_Position = u_projection * (volume.model * vec4(unit, 1.0));
}
