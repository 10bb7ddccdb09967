  // Highlight mask from Eq. (1) per fragment against the specular threshold (crisp edges),
  // light by light as the cluster filter labels them, with VTK's material uniforms.
  float toonMaskValue = -1.0;
  for (int toonLight = 0; toonLight < toonLightCount; ++toonLight)
  {
    vec3 toonL = (toonLightPositional & (1 << toonLight)) != 0
      ? normalize(toonLightVC[toonLight] - vertexVC.xyz) : toonLightVC[toonLight];
    float toonLightN = dot(toonN, toonL);
    float toonIntensity = ambientIntensity;
    if (toonLightN > 0.0)
    {
      toonIntensity += toonIl[toonLight] * diffuseIntensity * toonLightN;
      vec3 toonH = toonL + toonV;
      float toonHLength = length(toonH);
      float toonNH = toonHLength > 0.0 ? dot(toonN, toonH) / toonHLength : 0.0;
      if (toonNH > 0.0)
      {
        toonIntensity += toonIl[toonLight] * specularIntensity * pow(toonNH, specularPowerUniform);
      }
    }
    toonMaskValue = max(toonMaskValue, toonIntensity);
  }
  float toonMaskEdge = toonSpecularThreshold;
  //TOON::MaskEnd
