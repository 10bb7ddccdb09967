  // Outline: where the surface turns away from the eye (N.V near zero).
  if (abs(dot(toonN, toonV)) < toonOutlineWidth)
  {
    toonColor = toonOutlineColor;
  }
