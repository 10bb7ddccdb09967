//VTK::TCoord::Impl
  // ToonHighlights after VTK's textures: the highlight and the pattern on top of the
  // (textured) tone.
  toonColor = gl_FragData[0].rgb;
  //TOON::Highlight
  //TOON::Outline
  gl_FragData[0].rgb = toonColor;
