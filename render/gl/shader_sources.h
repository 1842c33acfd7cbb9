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
uniform int u_clip_at_ground;  // 1 for meshes, 0 (the default) for the ground itself
uniform float u_ground_z;      // the ground plane's height (world.ground.height_m)
out vec3 v_world;
out vec3 v_normal;
out vec4 v_color;
out vec4 v_light;
out vec3 v_local;
invariant gl_Position;  // the same depth in the programs with and without shadows (drawn over each other)
void main() {
  vec4 world = i_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = transpose(inverse(mat3(i_model))) * a_normal;
  v_color = i_color;
  v_light = u_light_view_proj * world;
  v_local = a_position;
  // Meshes are clipped at the ground plane: exactly and the same way whether the ground is drawn after them
  // (and depth-tested) or before them (multisampled layer over it). 1 mm up, so a face lying on the ground
  // does not fight it. (llvmpipe clips by a written gl_ClipDistance even with GL_CLIP_DISTANCE0 off.)
  gl_ClipDistance[0] = u_clip_at_ground == 1 ? world.z - u_ground_z - 1e-3 : 1.0;
  gl_Position = u_view_proj * world;
}
)";

// Shared lighting: sun with PCF shadow, sky/ground hemisphere ambient, a little specular, distance fog.
// Prefixed by "#version 330 core" and the defines ROTORLAB_SHADOWS and ROTORLAB_FOG (0 or 1; GlDevice):
// a CPU rasteriser runs both sides of a branch, so the shadow lookup and the fog are compiled in or out
// rather than switched by a uniform. Without fog a pixel is what the fogged program gives it nearer
// than the fog's start (smoothstep is exactly 0 there, and mix with 0 the colour itself).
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
  // Four rotated-grid taps of hardware 2x2 PCF: soft edges about three texels wide (on the ground).
  // textureLod: the map has one level, and skipping the derivative (LOD) work is faster on llvmpipe.
  float s = textureLod(u_shadow_map, vec3(p.xy + vec2(-0.9, -0.4) * texel, z), 0.0);
  s += textureLod(u_shadow_map, vec3(p.xy + vec2(0.4, -0.9) * texel, z), 0.0);
  s += textureLod(u_shadow_map, vec3(p.xy + vec2(0.9, 0.4) * texel, z), 0.0);
  s += textureLod(u_shadow_map, vec3(p.xy + vec2(-0.4, 0.9) * texel, z), 0.0);
  return s * 0.25;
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
#if ROTORLAB_FOG
  c = mix(c, u_horizon, smoothstep(u_fog_m.x, u_fog_m.y, distance(u_eye, v_world)));
#endif
  return c;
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

// Ground plane z = u_ground_z: metric grid (1 m lines, stronger every 5 m), anti-aliased from screen derivatives.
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
#if ROTORLAB_FOG
  color = mix(color, u_horizon, smoothstep(u_fog_m.x, u_fog_m.y, 1.0 / gl_FragCoord.w));  // view depth: free, unlike distance()
#endif
  frag_color = vec4(color, 1.0);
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
uniform float u_ground_z;
out vec4 frag_color;
void main() {
  vec2 ndc = gl_FragCoord.xy / u_viewport_px * 2.0 - 1.0;
  vec4 a = u_inverse_view_proj * vec4(ndc, -1.0, 1.0);
  vec4 b = u_inverse_view_proj * vec4(ndc, 1.0, 1.0);
  vec3 dir = normalize(b.xyz / b.w - a.xyz / a.w);
  float up = clamp(dir.z, 0.0, 1.0);
  frag_color = vec4(mix(u_horizon, u_zenith, sqrt(up)), 1.0);
  // An orthographic side view sees the ground plane edge-on: show what lies below it as ground.
  if (a.z / a.w < u_ground_z && abs(dir.z) < 1e-3) frag_color = vec4(u_below_ground, 1.0);
}
)";

// The multisampled layer's rectangles (FrameTargets): each quad given in pixels of the buffer drawn into.
// One draw copies all of them in, one draws them back: llvmpipe's blit sets its target anew for every
// rectangle, which ends a scene each time (its threads meet at every end, and each rectangle cost a pass).
inline constexpr const char* kLayerVertex = R"(#version 330 core
layout(location = 0) in vec2 a_px;
uniform vec2 u_target_px;
void main() { gl_Position = vec4(a_px / u_target_px * 2.0 - 1.0, 0.0, 1.0); }
)";

// The base into every sample of the layer, with the far depth (the layer's row 0 is the frame's row u_dy_px).
inline constexpr const char* kLayerCopyFragment = R"(#version 330 core
uniform sampler2D u_base;
uniform int u_dy_px;
out vec4 frag_color;
void main() {
  frag_color = texelFetch(u_base, ivec2(gl_FragCoord.xy) + ivec2(0, u_dy_px), 0);
  gl_FragDepth = 1.0;
}
)";

// The layer's samples averaged back into the base: what a resolving blit gives, to the bit.
inline constexpr const char* kLayerResolveFragment = R"(#version 330 core
uniform sampler2DMS u_layer;
uniform int u_dy_px;
uniform int u_samples;
out vec4 frag_color;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy) - ivec2(0, u_dy_px);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < u_samples; ++i) sum += texelFetch(u_layer, p, i);
  frag_color = sum / float(u_samples);
}
)";

// FXAA 3.11 (Lottes 2011, "FXAA", NVIDIA white paper; the "quality" pixel shader), written from the paper's
// algorithm: a pixel whose 3x3 neighbourhood has little luma contrast is passed through (most of a frame:
// one cheap test); on an edge, the edge's direction and the side of steeper gradient are found, the edge
// is followed both ways until its luma leaves the pair's average (search steps kSteps), and the pixel is
// re-sampled with a bilinear tap moved towards the neighbour across the edge by how far the pixel is from
// the nearer end of the span; single-pixel features (subpixel aliasing) get a low-pass blend instead.
// The scene is drawn upside down in y; the filter is symmetric, so that does not matter.
inline constexpr const char* kFxaaFragment = R"(#version 330 core
uniform sampler2D u_scene;
uniform vec2 u_rcp_frame;  // 1 / size in pixels
out vec4 frag_color;
const float kEdgeThreshold = 0.125;     // minimum local contrast, relative to the brightest luma
const float kEdgeThresholdMin = 0.0312; // ... and absolute: dark noise is left alone
const float kSubpix = 0.75;             // strength of the subpixel low-pass
const int kStepCount = 8;
const float kSteps[8] = float[8](1.0, 1.5, 2.0, 2.0, 2.0, 2.0, 4.0, 8.0);
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
float luma_at(vec2 uv) { return luma(textureLod(u_scene, uv, 0.0).rgb); }
void main() {
  ivec2 size = textureSize(u_scene, 0);
  ivec2 ip = ivec2(gl_FragCoord.xy);
  ivec2 top = size - 1;
  vec3 rgbM = texelFetch(u_scene, ip, 0).rgb;
  float lumaM = luma(rgbM);
  float lumaS = luma(texelFetch(u_scene, clamp(ip + ivec2(0, 1), ivec2(0), top), 0).rgb);
  float lumaE = luma(texelFetch(u_scene, clamp(ip + ivec2(1, 0), ivec2(0), top), 0).rgb);
  float lumaN = luma(texelFetch(u_scene, clamp(ip + ivec2(0, -1), ivec2(0), top), 0).rgb);
  float lumaW = luma(texelFetch(u_scene, clamp(ip + ivec2(-1, 0), ivec2(0), top), 0).rgb);
  float rangeMax = max(max(lumaN, lumaW), max(lumaE, max(lumaS, lumaM)));
  float rangeMin = min(min(lumaN, lumaW), min(lumaE, min(lumaS, lumaM)));
  float range = rangeMax - rangeMin;
  if (range < max(kEdgeThresholdMin, rangeMax * kEdgeThreshold)) {
    frag_color = vec4(rgbM, 1.0);
    return;
  }
  float lumaNW = luma(texelFetch(u_scene, clamp(ip + ivec2(-1, -1), ivec2(0), top), 0).rgb);
  float lumaSE = luma(texelFetch(u_scene, clamp(ip + ivec2(1, 1), ivec2(0), top), 0).rgb);
  float lumaNE = luma(texelFetch(u_scene, clamp(ip + ivec2(1, -1), ivec2(0), top), 0).rgb);
  float lumaSW = luma(texelFetch(u_scene, clamp(ip + ivec2(-1, 1), ivec2(0), top), 0).rgb);
  // Edge direction: second differences across rows (horizontal edge) against across columns.
  float lumaNS = lumaN + lumaS, lumaWE = lumaW + lumaE;
  float edgeHorz = abs(-2.0 * lumaW + lumaNW + lumaSW) + 2.0 * abs(-2.0 * lumaM + lumaNS) +
                   abs(-2.0 * lumaE + lumaNE + lumaSE);
  float edgeVert = abs(-2.0 * lumaN + lumaNW + lumaNE) + 2.0 * abs(-2.0 * lumaM + lumaWE) +
                   abs(-2.0 * lumaS + lumaSW + lumaSE);
  bool horzSpan = edgeHorz >= edgeVert;
  float lengthSign = horzSpan ? u_rcp_frame.y : u_rcp_frame.x;  // the step across the edge
  if (!horzSpan) { lumaN = lumaW; lumaS = lumaE; }
  float gradientN = lumaN - lumaM, gradientS = lumaS - lumaM;
  bool pairN = abs(gradientN) >= abs(gradientS);
  float gradientScaled = 0.25 * max(abs(gradientN), abs(gradientS));
  float lumaNN = (pairN ? lumaN : lumaS) + lumaM;  // twice the average of the pair across the edge
  if (pairN) lengthSign = -lengthSign;
  // Subpixel aliasing: how far the centre stands out of its 3x3 low-pass.
  float subpixA = 2.0 * (lumaNS + lumaWE) + (lumaNW + lumaSW + lumaNE + lumaSE);
  float subpixC = clamp(abs(subpixA * (1.0 / 12.0) - lumaM) / range, 0.0, 1.0);
  float subpixF = (-2.0 * subpixC + 3.0) * subpixC * subpixC;
  // Walk along the edge, half a pixel towards the pair, both ways.
  vec2 posM = (vec2(ip) + 0.5) * u_rcp_frame;
  vec2 posB = posM;
  vec2 offNP = horzSpan ? vec2(u_rcp_frame.x, 0.0) : vec2(0.0, u_rcp_frame.y);
  if (horzSpan) posB.y += 0.5 * lengthSign; else posB.x += 0.5 * lengthSign;
  vec2 posN = posB - offNP * kSteps[0], posP = posB + offNP * kSteps[0];
  float lumaEndN = luma_at(posN) - 0.5 * lumaNN, lumaEndP = luma_at(posP) - 0.5 * lumaNN;
  bool doneN = abs(lumaEndN) >= gradientScaled, doneP = abs(lumaEndP) >= gradientScaled;
  for (int i = 1; i < kStepCount && !(doneN && doneP); ++i) {
    if (!doneN) { posN -= offNP * kSteps[i]; lumaEndN = luma_at(posN) - 0.5 * lumaNN; doneN = abs(lumaEndN) >= gradientScaled; }
    if (!doneP) { posP += offNP * kSteps[i]; lumaEndP = luma_at(posP) - 0.5 * lumaNN; doneP = abs(lumaEndP) >= gradientScaled; }
  }
  float dstN = horzSpan ? posM.x - posN.x : posM.y - posN.y;
  float dstP = horzSpan ? posP.x - posM.x : posP.y - posM.y;
  bool lumaMLTZero = lumaM - 0.5 * lumaNN < 0.0;
  bool directionN = dstN < dstP;
  // Blend only when the nearer end's luma lies on the other side of the average than the centre's.
  bool goodSpan = ((directionN ? lumaEndN : lumaEndP) < 0.0) != lumaMLTZero;
  float pixelOffset = goodSpan ? 0.5 - min(dstN, dstP) / (dstN + dstP) : 0.0;
  float offset = max(pixelOffset, subpixF * subpixF * kSubpix);
  if (horzSpan) posM.y += offset * lengthSign; else posM.x += offset * lengthSign;
  frag_color = vec4(textureLod(u_scene, posM, 0.0).rgb, 1.0);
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
