// Mesh program, fragment stage: a two-sided headlight. Flat shading takes the face normal from
// the screen-space derivatives of the position, so no per-face normals are stored. The light
// only scales the colour (no specular, no coloured ambient), which keeps its chromaticity: the
// screenshot tests classify clers labels by it.
#version 330 core

in vec3 v_view_position;
in vec3 v_view_normal;
in vec4 v_color;

uniform int u_flat;           // 1: face normals from dFdx/dFdy
uniform float u_ambient;      // light share that does not depend on the normal
uniform vec4 u_override;      // alpha > 0: draw in this colour unlit (wireframe pass)

out vec4 frag_color;

void main() {
  if (u_override.a > 0.0) {
    frag_color = u_override;
    return;
  }
  vec3 n = u_flat == 1 ? cross(dFdx(v_view_position), dFdy(v_view_position)) : v_view_normal;
  float len = length(n);
  float diffuse = len > 0.0 ? abs(dot(n / len, normalize(-v_view_position))) : 1.0;
  float light = u_ambient + (1.0 - u_ambient) * diffuse;
  frag_color = vec4(v_color.rgb * light, 1.0);
}
