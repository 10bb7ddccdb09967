  // Highlight mask from the per-vertex labels, interpolated (the paper).
  bool toonIsSpecular = toonSpecularVSOutput >= 0.5;
