// SPDX-License-Identifier: BSD-3-Clause
//
// Tone functions of the hatching mapper. Inserted before the lighting declarations of the
// fragment shader. Their CPU twins are in vtkHatchingMath.h: keep both identical.
//
// T: screen or stroke-map value in [0,1], 1 = paper; I: target intensity in [0,1].
// Each threshold returns the paper amount of the pixel (ink is 1 - that).

uniform sampler2D hatchPattern;
// Per-draw constants: uniforms of these names in the vertex shader, passed on as flat
// inputs (vtkHatchingShaderComposer::AddConstants). llvmpipe (Mesa 22) reads a uniform
// in a fragment shader at several instructions per pixel and scalar, a flat input at
// about the cost of a constant; the values are the same bits. The line screen on mesh
// coordinates and the cross-hatching along curvature coordinates read the uniforms
// (HATCH_UNIFORM_CONSTANTS): their inputs fit in one slot fewer so
// (vtkHatchingShaderComposer::UniformConstants).
// hatch coordinates -> pattern texture coordinates: st = (dot(m.xy, p), dot(m.zw, p)) + offset
#if defined(HATCH_UNIFORM_CONSTANTS)
uniform vec4 hatchPatternMatrix;
uniform vec2 hatchPatternOffset;
uniform float hatchSharpness;
uniform vec3 hatchInkColor;
uniform vec3 hatchPaperColor;
#else
flat in vec4 hatchPatternMatrixVSOutput;
#define hatchPatternMatrix hatchPatternMatrixVSOutput
flat in vec2 hatchPatternOffsetVSOutput;
#define hatchPatternOffset hatchPatternOffsetVSOutput
flat in float hatchSharpnessVSOutput;
#define hatchSharpness hatchSharpnessVSOutput
flat in vec3 hatchInkColorVSOutput;
#define hatchInkColor hatchInkColorVSOutput
flat in vec3 hatchPaperColorVSOutput;
#define hatchPaperColor hatchPaperColorVSOutput
#endif
#if defined(HATCH_TONE_DATA) || defined(HATCH_TONE_DATA_LIGHT)
in float hatchToneVSOutput; // intensity from a data array, mapped on the CPU
#endif

float hatchLuminance(vec3 rgb)
{
  return dot(rgb, vec3(0.2126, 0.7152, 0.0722));
}

// Square root and its inverse from the float's bits (the float-bits logarithm, exponent
// plus mantissa, halved by one shift): the square root exact at powers of four and at
// most 6.1% above between, the inverse within 3.4% (Lomont's constant). llvmpipe (Mesa 22)
// evaluates sqrt, inversesqrt (a square root and a division) and divisions as
// instructions whose latency lies on the pixel's dependency chain, which costs a frame
// far more time than their count; these take two integer operations. For ramp widths
// and a stroke's reach, not for tone. x >= 0 (the sign bit is dropped). Twins:
// vtkHatching::SqrtBits and InverseSqrtBits.
float hatchSqrtBits(float x)
{
#if __VERSION__ >= 330 || defined(GL_ARB_shader_bit_encoding)
  return intBitsToFloat(((floatBitsToInt(x) & 0x7fffffff) >> 1) + 0x1fc00000);
#else
  return sqrt(abs(x));
#endif
}

float hatchInverseSqrtBits(float x)
{
#if __VERSION__ >= 330 || defined(GL_ARB_shader_bit_encoding)
  return intBitsToFloat(0x5f375a86 - ((floatBitsToInt(x) & 0x7fffffff) >> 1));
#else
  return inversesqrt(abs(x));
#endif
}

vec2 hatchInverseSqrtBits(vec2 x)
{
#if __VERSION__ >= 330 || defined(GL_ARB_shader_bit_encoding)
  return intBitsToFloat(ivec2(0x5f375a86) - ((floatBitsToInt(x) & ivec2(0x7fffffff)) >> 1));
#else
  return inversesqrt(abs(x));
#endif
}

#if defined(HATCH_LIGHT_ONLY)
// The tone from the light alone, as an illustrator shades: called before VTK's lighting
// code, it makes the material white (of the surface's ambient and diffuse intensities ka
// and kd; the specular colour is the property's own) so that VTK's lit colour is the
// lights' alone, as vtkLightingMapPass's luminance pass does. Returns the surface
// colour, for the colour ink.
vec3 hatchWhiteMaterial(inout vec3 ambient, inout vec3 diffuse, float ka, float kd)
{
  vec3 surface = clamp(ambient + diffuse, 0.0, 1.0);
  ambient = vec3(ka);
  diffuse = vec3(kd);
  return surface;
}
#endif

// Freudenberg's smooth threshold taken literally.
float hatchThresholdSeed(float T, float I, float c)
{
  return clamp(1.0 - c * (1.0 - (T + I)), 0.0, 1.0);
}

// Paper amount of a ramp w wide in T at ink coverage a = 1 - I: centred on T = a, so a
// uniform T inks a in mid tones; near both ends it is moved so the mean ink stays a:
// none at a = 0 (white is paper, not the half-inked darkest values of a centred ramp)
// and all at a = 1.
float hatchRamp(float T, float a, float w)
{
  w = max(w, 1e-4);
  float h = 0.5 * min(w, 1.0);
  // e = sqrt(4 h a) - h below h, 1 + h - sqrt(4 h (1 - a)) above 1 - h, else a (h <= 1/2:
  // at most one end applies); one sqrt of the end that applies, selected without a
  // branch (llvmpipe evaluates both sides of a branch that varies across pixels)
  bool low = a < h;
  float r = sqrt(4.0 * h * max(low ? a : 1.0 - a, 0.0));
  float e = low ? r - h : (a > 1.0 - h ? 1.0 + h - r : a);
  return clamp(0.5 + (T - e) / w, 0.0, 1.0);
}

// The same ramp 1/c wide: mean ink of a uniform screen is 1 - I.
float hatchThreshold(float T, float I, float c)
{
  return hatchRamp(T, 1.0 - I, 1.0 / c);
}

// Sharpness from the pattern's change across one pixel (w = fwidth(T)): edges stay
// one pixel wide; halftone screens finer than a pixel fade to the flat tone I.
float hatchThresholdAntialiased(float T, float I, float w)
{
  float edge = hatchRamp(T, 1.0 - I, w);
#if defined(HATCH_HALFTONE)
  return mix(edge, I, smoothstep(0.5, 1.0, w));
#else
  return edge;
#endif
}
