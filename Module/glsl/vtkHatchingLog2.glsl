// SPDX-License-Identifier: BSD-3-Clause
//
// The octave level's logarithm, for the fragment shader (vtkHatchingOctavesFS) and the
// vertex shader (vtkHatchingOctaveLevelVS) alike, so that a level taken at a vertex and
// one taken per pixel agree.

// log2 of q > 0 exact at powers of two and linear in between: the float's exponent plus
// its mantissa. The octave blend is its fraction, continuous and monotonic as the exact
// logarithm's but without the polynomials llvmpipe evaluates log2 with (the float bits
// are core in GLSL 3.30, ARB_shader_bit_encoding before it; the composer enables the
// extension). Twin: vtkHatching::OctaveLog2.
float hatchOctaveLog2(float q)
{
#if __VERSION__ >= 330 || defined(GL_ARB_shader_bit_encoding)
  int bits = floatBitsToInt(q);
  return float((bits >> 23) - 127) + (intBitsToFloat((bits & 0x007fffff) | 0x3f800000) - 1.0);
#else
  float e = floor(log2(q));
  return e + (q * exp2(-e) - 1.0);
#endif
}
