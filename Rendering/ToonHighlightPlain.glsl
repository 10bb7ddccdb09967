  // Plain toon highlight: one flat colour on the highlight region (with a keyline along its
  // border when an automatic colour does not stand out against the tone).
  if (toonIsSpecular)
  {
    vec3 toonTop = toonMaskBorder && toonNeedsKeyline(toonColor) > 0.5 ? toonKeylineColor(toonColor)
                                                                        : toonHighlightColor;
    toonColor = mix(toonColor, toonTop, toonMaskCoverage);
  }
