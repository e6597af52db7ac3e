  // Hatching: VTK's lit colour above sets the target intensity I; specular
  // highlights raise it to paper white. The pattern value T at this fragment decides
  // between ink and paper. Written here, inside Light::Impl, so that render passes
  // that rewrite the lighting lines (shadows) or read the result later still work.
  {
    vec2 hatchP = hatchCoordinates();
    vec2 hatchST = vec2(dot(hatchPatternMatrix.xy, hatchP), dot(hatchPatternMatrix.zw, hatchP))
      + hatchPatternOffset;
    float hatchT = texture(hatchPattern, hatchST).r;
    float hatchI = clamp(hatchLuminance(gl_FragData[0].rgb), 0.0, 1.0);
#if defined(HATCH_THRESHOLD_ANTIALIASED)
    float hatchPaper = hatchThresholdAntialiased(hatchT, hatchI, fwidth(hatchT));
#elif defined(HATCH_THRESHOLD_SEED)
    float hatchPaper = hatchThresholdSeed(hatchT, hatchI, hatchSharpness);
#else
    float hatchPaper = hatchThreshold(hatchT, hatchI, hatchSharpness);
#endif
    gl_FragData[0].rgb = mix(hatchInkColor, hatchPaperColor, hatchPaper);
  }
