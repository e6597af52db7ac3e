  // Hatching: VTK's lit colour above sets the target intensity I; specular
  // highlights raise it to paper white. The pattern at this fragment decides between
  // ink and paper. Written here, inside Light::Impl, so that render passes that
  // rewrite the lighting lines (shadows) or read the result later still work.
  {
    float hatchI = clamp(hatchLuminance(gl_FragData[0].rgb), 0.0, 1.0);
#if defined(HATCH_TONE_DATA)
    hatchI = hatchToneVSOutput; // the data alone: a flat tone per point
#elif defined(HATCH_TONE_DATA_LIGHT)
    hatchI *= hatchToneVSOutput; // the data sets how dark, the light modulates it
#endif
    float hatchPaper = hatchPaperAmount(hatchApplyToneCurve(hatchI));
    gl_FragData[0].rgb = mix(hatchInkColor, hatchPaperColor, hatchPaper);
#if defined(HATCH_EDGE_MIX)
    gl_FragData[0].rgb = mix(gl_FragData[0].rgb, edgeColor, HATCH_EDGE_MIX);
#endif
  }
