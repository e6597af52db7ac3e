  // Hatching: VTK's lit colour above (of a white material with HATCH_LIGHT_ONLY) sets
  // the target intensity I; specular highlights raise it to paper white. The pattern at
  // this fragment decides between ink and paper. Written here, inside Light::Impl, so that render passes that
  // rewrite the lighting lines (shadows) or read the result later still work.
  {
    float hatchI = clamp(hatchLuminance(gl_FragData[0].rgb), 0.0, 1.0);
#if defined(HATCH_TONE_DATA)
    hatchI = hatchToneVSOutput; // the data alone: a flat tone per point
#elif defined(HATCH_TONE_DATA_LIGHT)
    hatchI *= hatchToneVSOutput; // the data sets how dark, the light modulates it
#endif
    vec3 hatchInk = hatchInkColor;
#if defined(HATCH_INK_FROM_COLOR) && defined(HATCH_LIGHT_ONLY)
    // the surface's colour is the ink; the light alone set the tone
    hatchInk = hatchSurfaceColor;
#elif defined(HATCH_INK_FROM_COLOR)
    // the surface's colour is the ink; under VTK's lighting the tone is the light's
    // share of it (lit luminance over the colour's), so colours differ in hue only
    hatchInk = clamp(ambientColor + diffuseColor, 0.0, 1.0);
#if defined(HATCH_LIT) && !defined(HATCH_TONE_DATA)
    hatchI = clamp(hatchI / max(hatchLuminance(hatchInk), 1e-3), 0.0, 1.0);
#endif
#endif
#if defined(HATCH_LIGHTMAP)
    hatchDetailShift = hatchLightmapShift(); // coarser strokes where d < 1
#endif
    float hatchPaper = hatchPaperAmount(hatchApplyToneCurve(hatchI));
    vec3 hatchPaperRGB = hatchPaperColor;
#if defined(HATCH_PAPER_IMAGE)
    vec4 hatchPaperTex = hatchPaperTexel();
    hatchPaperRGB *= hatchPaperTex.rgb;
    hatchPaper = max(hatchPaper, hatchPaperTex.a); // rough paper breaks the ink
#endif
#if defined(HATCH_BLACK_ON_WHITE)
    // black ink on white paper (the style's default colours): the mix below, without
    // reading the two colours per pixel (llvmpipe loads flat inputs per pixel quad)
    gl_FragData[0].rgb = vec3(hatchPaper);
#else
    gl_FragData[0].rgb = mix(hatchInk, hatchPaperRGB, hatchPaper);
#endif
#if defined(HATCH_EDGE_MIX)
    gl_FragData[0].rgb = mix(gl_FragData[0].rgb, edgeColor, HATCH_EDGE_MIX);
#endif
#if defined(HATCH_COVERAGE)
    // vector export (vtkHatchingVectorExporter): r the ink coverage, g marks a hatched
    // pixel; the colours are read from an ordinary render
    float hatchCoverage = 1.0 - hatchPaper;
#if defined(HATCH_EDGE_MIX)
    hatchCoverage = mix(hatchCoverage, 1.0, HATCH_EDGE_MIX);
#endif
    gl_FragData[0].rgb = vec3(hatchCoverage, 1.0, 0.0);
#endif
  }
