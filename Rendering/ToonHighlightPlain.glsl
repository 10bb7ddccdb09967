  // Plain toon highlight: one flat colour on the highlight region.
  if (toonIsSpecular)
  {
    toonColor = toonHighlightColor;
  }
