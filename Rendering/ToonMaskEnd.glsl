  bool toonIsSpecular = toonMaskValue >= toonMaskEdge;
  // The mask's border, about 1.5 pixels wide inside the region (for the keyline); the
  // derivative is taken here, in uniform control flow.
  bool toonMaskBorder = toonMaskValue - toonMaskEdge < 1.5 * fwidth(toonMaskValue);
