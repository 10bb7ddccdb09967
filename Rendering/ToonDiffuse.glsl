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
    vec3 toonL = toonLightPositional[toonLight] != 0
      ? normalize(toonLightVC[toonLight] - vertexVC.xyz) : toonLightVC[toonLight];
    toonDiffuseLight += toonIl[toonLight] * max(dot(toonN, toonL), 0.0);
  }
  int toonBand =
    clamp(int(floor(min(toonDiffuseLight, 1.0) * float(toonToneCount))), 0, toonToneCount - 1);
  vec3 toonColor = toonToneSet[toonBand] != 0 ? toonTones[toonBand]
    : ambientColor + diffuseColor * toonToneLevels[toonBand] * toonLightTint;
  //TOON::Mask
  gl_FragData[0] = vec4(toonColor, opacity);
