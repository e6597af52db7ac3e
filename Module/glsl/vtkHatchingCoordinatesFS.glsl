// SPDX-License-Identifier: BSD-3-Clause
//
// Where the pattern is placed on the surface: one function, chosen at shader build
// time. New coordinate modes add a branch here and their inputs in the mapper.
#if defined(HATCH_COORDINATES_TCOORD)
in vec2 hatchTCoordVSOutput;
vec2 hatchCoordinates()
{
  return hatchTCoordVSOutput;
}
#else
// screen space: the pattern is fixed to the paper, in pixels
vec2 hatchCoordinates()
{
  return gl_FragCoord.xy;
}
#endif
