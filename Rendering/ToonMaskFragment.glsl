  // Highlight mask from Eq. (1) per fragment against the specular threshold (crisp edges).
  float toonIntensity = toonIa * toonKa;
  if (toonLN > 0.0)
  {
    toonIntensity += toonIl * toonKd * toonLN;
    vec3 toonH = toonL + toonV;
    float toonHLength = length(toonH);
    float toonNH = toonHLength > 0.0 ? dot(toonN, toonH) / toonHLength : 0.0;
    if (toonNH > 0.0)
    {
      toonIntensity += toonIl * toonKs * pow(toonNH, toonPower);
    }
  }
  bool toonIsSpecular = toonIntensity >= toonSpecularThreshold;
