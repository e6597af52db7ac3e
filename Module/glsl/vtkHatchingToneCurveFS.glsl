// SPDX-License-Identifier: BSD-3-Clause
//
// Tone curve: the target intensity I is remapped before the pattern is thresholded,
// I' = curve(I ^ gamma). Uniforms only, so changing the curve rebuilds nothing. The
// CPU twin is vtkHatching::ApplyToneCurve in vtkHatchingMath.h: keep both identical.
// The mapper leaves HATCH_TONE_CURVE out until a gamma or a curve is first used:
// llvmpipe evaluates both sides of a branch, so the unused code would still cost.

#define HATCH_TONE_CURVE_SAMPLES 65
uniform float hatchToneGamma;  // 1: unchanged; above 1 darker, below 1 lighter
uniform int hatchToneCurveOn;  // 0: no curve
uniform float hatchToneCurve[HATCH_TONE_CURVE_SAMPLES]; // curve at I = i / 64

float hatchApplyToneCurve(float I)
{
  I = clamp(I, 0.0, 1.0);
#if defined(HATCH_TONE_CURVE)
  if (hatchToneGamma != 1.0)
  {
    I = pow(I, hatchToneGamma);
  }
  if (hatchToneCurveOn != 0)
  {
    float x = I * float(HATCH_TONE_CURVE_SAMPLES - 1);
    int i = int(min(floor(x), float(HATCH_TONE_CURVE_SAMPLES - 2)));
    I = clamp(mix(hatchToneCurve[i], hatchToneCurve[i + 1], x - float(i)), 0.0, 1.0);
  }
#endif
  return I;
}
