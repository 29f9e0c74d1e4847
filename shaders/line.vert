// Line program, vertex stage: coloured segments (paths, gates, circles, markers).
#version 330 core

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;

uniform mat4 u_view;
uniform mat4 u_projection;
uniform float u_depth_bias;  // pulls lines toward the eye (NDC z) so they win over the surface

out vec4 v_color;

void main() {
  vec4 clip = u_projection * u_view * vec4(a_position, 1.0);
  clip.z -= u_depth_bias * clip.w;
  gl_Position = clip;
  v_color = a_color;
}
