  // Hatching: VTK's lit colour above sets the target intensity I; specular
  // highlights raise it to paper white. The pattern at this fragment decides between
  // ink and paper. Written here, inside Light::Impl, so that render passes that
  // rewrite the lighting lines (shadows) or read the result later still work.
  {
    float hatchI = clamp(hatchLuminance(gl_FragData[0].rgb), 0.0, 1.0);
    float hatchPaper = hatchPaperAmount(hatchI);
    gl_FragData[0].rgb = mix(hatchInkColor, hatchPaperColor, hatchPaper);
  }
