  // Projected pattern: the fragment's projector (picked per vertex, so border triangles
  // agree), accepted only inside its frustum and its depth range (clip z in [-1, 1]), so a
  // surface behind the highlight never receives the pattern.
  int toonLocalProjector = int(floor(toonProjectorVSOutput + 0.5));
  int toonProjectorId = toonLocalProjector >= 0 ? toonLocalProjector + toonProjectorOffset : -1;
  if (toonIsSpecular && toonProjectorId >= 0 && toonProjectorId < toonProjectorCount)
  {
    vec4 toonClip = vec4(dot(texelFetch(toonProjectors, ivec2(0, toonProjectorId), 0), toonPositionMCVSOutput),
      dot(texelFetch(toonProjectors, ivec2(1, toonProjectorId), 0), toonPositionMCVSOutput),
      dot(texelFetch(toonProjectors, ivec2(2, toonProjectorId), 0), toonPositionMCVSOutput),
      dot(texelFetch(toonProjectors, ivec2(3, toonProjectorId), 0), toonPositionMCVSOutput));
    vec3 toonNDC = toonClip.xyz / toonClip.w;
    if (toonClip.w > 0.0 && all(lessThanEqual(abs(toonNDC), vec3(1.0))))
    {
      vec4 toonTexel = texture(toonPattern, 0.5 * toonNDC.xy + 0.5);
      toonColor = mix(toonColor, toonHighlightColor * toonTexel.rgb, toonTexel.a);
    }
  }
