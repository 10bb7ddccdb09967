//VTK::Light::Impl
  // Toon diffuse (Lake et al.): N flat tones from L.N.
  // With several lights the tone follows the one that lights the fragment most.
  vec3 toonN = normalize(normalVCVSOutput);
  vec3 toonV = toonViewParallel != 0 ? vec3(0.0, 0.0, 1.0) : normalize(-vertexVC.xyz);
  float toonLN = -1.0;
  for (int toonLight = 0; toonLight < toonLightCount; ++toonLight)
  {
    vec3 toonL = toonLightPositional[toonLight] != 0
      ? normalize(toonLightVC[toonLight] - vertexVC.xyz) : toonLightVC[toonLight];
    toonLN = max(toonLN, dot(toonN, toonL));
  }
  int toonBand = clamp(int(floor(max(toonLN, 0.0) * float(toonToneCount))), 0, toonToneCount - 1);
  vec3 toonColor = toonTones[toonBand];
  //TOON::Mask
  //TOON::Highlight
  //TOON::Outline
  gl_FragData[0] = vec4(toonColor, opacity);
