  int toonLocalProjector = int(floor(toonProjector + 0.5));
  int toonProjectorId = toonLocalProjector >= 0 ? toonLocalProjector + toonProjectorOffset : -1;
  if (toonProjectorId >= 0 && toonProjectorId < toonProjectorCount)
  {
    toonProjectorRow0VSOutput = texelFetch(toonProjectors, ivec2(0, toonProjectorId), 0);
    toonProjectorRow1VSOutput = texelFetch(toonProjectors, ivec2(1, toonProjectorId), 0);
    toonProjectorRow2VSOutput = texelFetch(toonProjectors, ivec2(2, toonProjectorId), 0);
    toonProjectorRow3VSOutput = texelFetch(toonProjectors, ivec2(3, toonProjectorId), 0);
    toonProjectorStyleVSOutput = vec4(texelFetch(toonProjectors, ivec2(4, toonProjectorId), 0).rg, 0.0, 1.0);
  }
  else
  {
    toonProjectorRow0VSOutput = vec4(0.0);
    toonProjectorRow1VSOutput = vec4(0.0);
    toonProjectorRow2VSOutput = vec4(0.0);
    toonProjectorRow3VSOutput = vec4(0.0);
    toonProjectorStyleVSOutput = vec4(0.0);
  }
