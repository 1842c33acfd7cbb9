#pragma once
// GLSL 3.30 core sources of the renderer's programs. Colours are given in sRGB; lighting is done in
// (approximately) linear light by squaring on input and taking the square root on output.
namespace rotorlab {
namespace shaders {

// Instanced meshes: per-vertex position+normal (0, 1), per-instance model matrix (2..5) and colour (6).
inline constexpr const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in mat4 i_model;
layout(location = 6) in vec4 i_color;
uniform mat4 u_view_proj;
uniform mat4 u_light_view_proj;
out vec3 v_world;
out vec3 v_normal;
out vec4 v_color;
out vec4 v_light;
out vec3 v_local;
void main() {
  vec4 world = i_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = transpose(inverse(mat3(i_model))) * a_normal;
  v_color = i_color;
  v_light = u_light_view_proj * world;
  v_local = a_position;
  gl_Position = u_view_proj * world;
}
)";

// Shared lighting: sun with PCF shadow, sky/ground hemisphere ambient, a little specular, distance fog.
// Prefixed by kShadowsOn or kShadowsOff: a CPU rasteriser runs both sides of a branch, so the shadow
// lookup is compiled in or out rather than switched by a uniform.
inline constexpr const char* kShadowsOn =
    "#version 330 core\n#define ROTORLAB_SHADOWS 1\n#define ROTORLAB_SOFT_SHADOWS 0\n";
inline constexpr const char* kSoftShadowsOn =
    "#version 330 core\n#define ROTORLAB_SHADOWS 1\n#define ROTORLAB_SOFT_SHADOWS 1\n";
inline constexpr const char* kShadowsOff =
    "#version 330 core\n#define ROTORLAB_SHADOWS 0\n#define ROTORLAB_SOFT_SHADOWS 0\n";
inline constexpr const char* kLighting = R"(
uniform sampler2DShadow u_shadow_map;
uniform vec3 u_light_dir;
uniform vec3 u_eye;
uniform vec3 u_horizon;
uniform vec2 u_fog_m;
uniform float u_shadow_bias;
in vec3 v_world;
in vec3 v_normal;
in vec4 v_color;
in vec4 v_light;
in vec3 v_local;
out vec4 frag_color;
float sun_visibility() {
#if !ROTORLAB_SHADOWS
  return 1.0;
#else
  vec3 p = v_light.xyz / v_light.w * 0.5 + 0.5;
  if (p.z >= 1.0) return 1.0;
  vec2 texel = 1.0 / vec2(textureSize(u_shadow_map, 0));
  float z = p.z - u_shadow_bias;
#if ROTORLAB_SOFT_SHADOWS
  // Four rotated-grid taps of hardware 2x2 PCF: soft edges about three texels wide (on the ground).
  // textureLod: the map has one level, and skipping the derivative (LOD) work is faster on llvmpipe.
  float s = textureLod(u_shadow_map, vec3(p.xy + vec2(-0.9, -0.4) * texel, z), 0.0);
  s += textureLod(u_shadow_map, vec3(p.xy + vec2(0.4, -0.9) * texel, z), 0.0);
  s += textureLod(u_shadow_map, vec3(p.xy + vec2(0.9, 0.4) * texel, z), 0.0);
  s += textureLod(u_shadow_map, vec3(p.xy + vec2(-0.4, 0.9) * texel, z), 0.0);
  return s * 0.25;
#else
  return textureLod(u_shadow_map, vec3(p.xy, z), 0.0);  // one hardware 2x2 PCF tap (self-shadowing of meshes)
#endif
#endif
}
vec3 shade(vec3 srgb, vec3 n, float specular) {
  vec3 base = srgb * srgb;
  float sun = sun_visibility();
  float ndl = max(dot(n, u_light_dir), 0.0);
  vec3 v = normalize(u_eye - v_world);
  vec3 h = normalize(u_light_dir + v);
  float spec = specular * pow(max(dot(n, h), 0.0), 40.0) * sun;
  vec3 ambient = mix(vec3(0.16, 0.15, 0.14), vec3(0.36, 0.40, 0.48), 0.5 + 0.5 * n.z);
  vec3 lin = base * (ambient + vec3(1.0, 0.96, 0.90) * (0.85 * ndl * sun)) + vec3(spec);
  vec3 c = sqrt(lin);
  float fog = smoothstep(u_fog_m.x, u_fog_m.y, distance(u_eye, v_world));
  return mix(c, u_horizon, fog);
}
)";

// Fragment bodies below are appended to kLighting.
inline constexpr const char* kMeshFragment = R"(
uniform int u_disc;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  float alpha = v_color.a;
  if (u_disc == 1) {
    // Motion-blurred propeller: the blades sweep more of the circle near the root, the tips leave a rim.
    float r = length(v_local.xy) / 0.12;
    alpha *= mix(0.55, 0.30, r) + 0.45 * smoothstep(0.86, 0.93, r);
    alpha *= 1.0 - smoothstep(0.96, 1.0, r);
    n = vec3(0.0, 0.0, 1.0) * (gl_FrontFacing ? 1.0 : -1.0);
  }
  frag_color = vec4(shade(v_color.rgb, n, 0.25), alpha);
}
)";

// Ground plane z = 0: metric grid (1 m lines, stronger every 5 m), anti-aliased from screen derivatives.
inline constexpr const char* kGroundFragment = R"(
uniform vec3 u_ground_ambient;  // linear light: sky ambient
uniform vec3 u_ground_sun;      // linear light: sun on the flat ground
uniform vec3 u_ground_lit;      // sqrt(ambient + sun)
// Coverage of grid lines `spacing` apart and 2 half_width wide, for a pixel of `footprint` metres (1/that in
// inv_footprint): at least a pixel wide but then fainter, and faded out before it turns to moire.
float grid(vec2 p, vec2 footprint, vec2 inv_footprint, float spacing, float half_width) {
  vec2 d = abs(fract(p * (1.0 / spacing) - 0.5) - 0.5) * spacing;  // metres to the nearest line
  vec2 hw = max(vec2(half_width), 0.5 * footprint);
  vec2 cover = clamp((hw - d) * inv_footprint + 0.5, 0.0, 1.0) * min(vec2(1.0), 2.0 * half_width * inv_footprint);
  cover *= clamp(1.5 - footprint * (3.3 / spacing), 0.0, 1.0);
  return max(cover.x, cover.y);
}
void main() {
  vec2 p = v_world.xy;
  vec2 footprint = fwidth(p);
  vec2 inv_footprint = 1.0 / footprint;
  vec3 color = v_color.rgb;
  color = mix(color, vec3(0.50, 0.52, 0.55), 0.75 * grid(p, footprint, inv_footprint, 1.0, 0.010));
  color = mix(color, vec3(0.30, 0.32, 0.36), 0.90 * grid(p, footprint, inv_footprint, 5.0, 0.022));
  // A flat rough surface: sqrt(c^2 (ambient + sun)) = c sqrt(ambient + sun), so outside the shadow patch
  // the lit ground is the base colour times a constant factor (computed once, on the CPU).
#if ROTORLAB_SHADOWS
  color *= sqrt(u_ground_ambient + u_ground_sun * sun_visibility());
#else
  color *= u_ground_lit;
#endif
  float fog = smoothstep(u_fog_m.x, u_fog_m.y, 1.0 / gl_FragCoord.w);  // view depth: free, unlike distance()
  frag_color = vec4(mix(color, u_horizon, fog), 1.0);
}
)";

// Sky: a full-screen triangle at the far plane, coloured by the view ray's elevation.
inline constexpr const char* kSkyVertex = R"(#version 330 core
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

inline constexpr const char* kSkyFragment = R"(#version 330 core
uniform mat4 u_inverse_view_proj;
uniform vec2 u_viewport_px;
uniform vec3 u_horizon;
uniform vec3 u_zenith;
uniform vec3 u_below_ground;
out vec4 frag_color;
void main() {
  vec2 ndc = gl_FragCoord.xy / u_viewport_px * 2.0 - 1.0;
  vec4 a = u_inverse_view_proj * vec4(ndc, -1.0, 1.0);
  vec4 b = u_inverse_view_proj * vec4(ndc, 1.0, 1.0);
  vec3 dir = normalize(b.xyz / b.w - a.xyz / a.w);
  float up = clamp(dir.z, 0.0, 1.0);
  frag_color = vec4(mix(u_horizon, u_zenith, sqrt(up)), 1.0);
  // An orthographic side view sees the ground plane edge-on: show what lies below it as ground.
  if (a.z / a.w < 0.0 && abs(dir.z) < 1e-3) frag_color = vec4(u_below_ground, 1.0);
}
)";

inline constexpr const char* kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 2) in mat4 i_model;
uniform mat4 u_light_view_proj;
void main() { gl_Position = u_light_view_proj * (i_model * vec4(a_position, 1.0)); }
)";

inline constexpr const char* kDepthFragment = R"(#version 330 core
void main() {}
)";

}  // namespace shaders
}  // namespace rotorlab
