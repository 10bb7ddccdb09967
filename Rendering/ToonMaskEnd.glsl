  // The mask's coverage (1 inside; a ramp across the edge when soft) and, for the logic,
  // whether the fragment is in the highlight.
  float toonMaskPixel = fwidth(toonMaskValue);
  float toonMaskCoverage = toonSoftEdge(toonMaskValue, toonMaskEdge, toonMaskPixel,
    0.25 * max(toonMaskEdge, 0.1));
  bool toonIsSpecular = toonMaskCoverage > 0.0;
  // The mask's border, about 1.5 pixels wide inside the region (for the keyline); the
  // derivative is taken here, in uniform control flow.
  bool toonMaskBorder = toonMaskValue - toonMaskEdge < 1.5 * toonMaskPixel;
