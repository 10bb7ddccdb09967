//VTK::Light::Impl
  // Toon diffuse (Lake et al.): VTK's own colour (solid colour, scalars through the lookup
  // table, colour textures, computed above) lit in N flat tones: the diffuse light
  // sum(Il max(L.N, 0)), clamped to 1, picks the tone, whose colour is
  // ambientColor + diffuseColor * level * the colour of the renderer's brightest light (one
  // colour per tone: flat). Explicit tone colours replace it.
  vec3 toonN = normalize(normalVCVSOutput);
  vec3 toonV = toonViewParallel != 0 ? vec3(0.0, 0.0, 1.0) : normalize(-vertexVC.xyz);
  float toonDiffuseLight = 0.0;
  for (int toonLight = 0; toonLight < toonLightCount; ++toonLight)
  {
    vec3 toonL = (toonLightPositional & (1 << toonLight)) != 0
      ? normalize(toonLightVC[toonLight] - vertexVC.xyz) : toonLightVC[toonLight];
    toonDiffuseLight += toonIl[toonLight] * max(dot(toonN, toonL), 0.0);
  }
  float toonBandValue = min(toonDiffuseLight, 1.0) * float(toonToneCount);
  int toonBand = clamp(int(floor(toonBandValue)), 0, toonToneCount - 1);
  vec3 toonColor = toonExplicitTones && toonToneSet[toonBand] != 0 ? toonTones[toonBand]
    : ambientColor + diffuseColor * toonToneLevels[toonBand] * toonLightTint;
  // Soft tone edges: across the nearest band boundary, the tone below blends into the one
  // above (Softness 0: none; the derivative is taken in uniform control flow).
  float toonBandPixel = fwidth(toonBandValue);
  int toonBoundary = int(floor(toonBandValue + 0.5));
  if (toonSoftEdges && toonSoftness > 0.0 && toonBoundary > 0 && toonBoundary < toonToneCount)
  {
    int toonBelow = toonBoundary - 1;
    vec3 toonLow = toonExplicitTones && toonToneSet[toonBelow] != 0 ? toonTones[toonBelow]
      : ambientColor + diffuseColor * toonToneLevels[toonBelow] * toonLightTint;
    vec3 toonHigh = toonExplicitTones && toonToneSet[toonBoundary] != 0 ? toonTones[toonBoundary]
      : ambientColor + diffuseColor * toonToneLevels[toonBoundary] * toonLightTint;
    toonColor = mix(toonLow, toonHigh,
      toonSoftEdge(toonBandValue, float(toonBoundary), toonBandPixel, 0.5));
  }
  //TOON::Mask
  gl_FragData[0] = vec4(toonColor, opacity);
