// GLSL for the WebGL comparison path of lab 7: the same illumination model as
// src/shading/illumination.ts, evaluated where each shading procedure evaluates it —
// constant: per face (face normal, L from the face centre, in the vertex shader, `flat`);
// Gouraud: per vertex (7.4 normals), interpolated; Phong: per fragment from interpolated normals.
export const MESH_VERTEX_SHADER = `#version 300 es
precision highp float;
precision highp int;
in vec3 a_pos;
in vec3 a_vn;
in vec3 a_fn;
in vec3 a_fc;
uniform mat4 u_view;
uniform mat4 u_proj;
uniform int u_mode;
uniform vec2 u_size;
flat out vec3 v_flat;
out vec3 v_gouraud;
out vec3 v_n;
out vec3 v_p;
#include illuminate
void main() {
  gl_Position = u_proj * u_view * vec4(a_pos, 1.0);
  if (u_mode == 0 && gl_Position.w > 0.0) {
    // wireframe: the end points go to the centre of the pixel they fall in, as our Bresenham
    // lines start and end on whole pixels (drawLine rounds); lines that GL clips keep theirs
    vec2 win = (gl_Position.xy / gl_Position.w * 0.5 + 0.5) * u_size;
    win = floor(win) + 0.5;
    gl_Position.xy = (win / u_size * 2.0 - 1.0) * gl_Position.w;
  }
  v_flat = u_mode == 1 ? illuminate(a_fc, a_fn) : vec3(0.0);
  v_gouraud = u_mode == 2 ? illuminate(a_pos, a_vn) : vec3(0.0);
  v_n = a_vn;
  v_p = a_pos;
}`;

export const MESH_FRAGMENT_SHADER = `#version 300 es
precision highp float;
precision highp int;
uniform int u_mode;
uniform vec3 u_wire;
flat in vec3 v_flat;
in vec3 v_gouraud;
in vec3 v_n;
in vec3 v_p;
out vec4 outColor;
#include illuminate
void main() {
  vec3 I;
  if (u_mode == 1) I = v_flat;
  else if (u_mode == 2) I = v_gouraud;
  else if (u_mode == 3) {
    float l = length(v_n);
    I = illuminate(v_p, l > 0.0 ? v_n / l : v_n);
  } else I = u_wire;
  outColor = vec4(I / 255.0, 1.0);
}`;

/** (7.7), (7.9), (7.10) with clamping into 0..255, as illuminate() in src/shading/illumination.ts. */
const ILLUMINATE_GLSL = `
uniform vec3 u_light;
uniform vec3 u_eye;
uniform float u_Ia, u_ka, u_Ii, u_kd, u_ks, u_n, u_k;
uniform bool u_specular, u_distance;
uniform vec3 u_body;
uniform vec3 u_lightColor;
vec3 illuminate(vec3 p, vec3 n) {
  vec3 L = u_light - p;
  float r = length(L);
  if (r > 0.0) L /= r;
  float ln = dot(L, n);
  float diffuse = max(ln, 0.0);
  float spec = 0.0;
  if (u_specular && ln > 0.0) {
    vec3 V = u_eye - p;
    float vl = length(V);
    if (vl > 0.0) V /= vl;
    vec3 R = 2.0 * ln * n - L;
    float rv = dot(R, V);
    if (rv > 0.0) spec = u_ks * pow(rv, u_n);
  }
  float Ii = u_distance ? u_Ii / (r + u_k) : u_Ii;
  vec3 I = u_Ia * u_ka * u_body + Ii * u_lightColor * (u_kd * u_body * diffuse + spec);
  return clamp(I, 0.0, 255.0);
}`;

export const withIlluminate = (src: string): string => src.replace('#include illuminate', ILLUMINATE_GLSL);
