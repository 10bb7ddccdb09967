  // Highlight mask from the per-vertex labels, interpolated (the paper).
  float toonMaskValue = toonSpecularVSOutput;
  float toonMaskEdge = 0.5;
  //TOON::MaskEnd
