  // Projected pattern: the fragment's projector (picked per vertex, so border triangles
  // agree), accepted only inside its frustum and its depth range (clip z in [-1, 1]), so a
  // surface behind the highlight never receives the pattern; inside the highlight mask only
  // when the projector clips to it (the fifth texel's g).
  int toonLocalProjector = int(floor(toonProjectorVSOutput + 0.5));
  int toonProjectorId = toonLocalProjector >= 0 ? toonLocalProjector + toonProjectorOffset : -1;
  if (toonProjectorId >= 0 && toonProjectorId < toonProjectorCount &&
    (toonIsSpecular || texelFetch(toonProjectors, ivec2(4, toonProjectorId), 0).g < 0.5))
  {
    vec4 toonClip = vec4(dot(texelFetch(toonProjectors, ivec2(0, toonProjectorId), 0), toonPositionMCVSOutput),
      dot(texelFetch(toonProjectors, ivec2(1, toonProjectorId), 0), toonPositionMCVSOutput),
      dot(texelFetch(toonProjectors, ivec2(2, toonProjectorId), 0), toonPositionMCVSOutput),
      dot(texelFetch(toonProjectors, ivec2(3, toonProjectorId), 0), toonPositionMCVSOutput));
    vec3 toonNDC = toonClip.xyz / toonClip.w;
    vec2 toonUV = 0.5 * toonNDC.xy * toonPatternAspect + 0.5;
    if (toonClip.w > 0.0 && all(lessThanEqual(abs(toonNDC), vec3(1.0))) &&
      all(greaterThanEqual(toonUV, vec2(0.0))) && all(lessThanEqual(toonUV, vec2(1.0))))
    {
      vec4 toonTexel = textureLod(toonPattern, toonUV, 0.0);
      // The pattern fades in and out with its projector (temporal coherence).
      float toonOpacity = texelFetch(toonProjectors, ivec2(4, toonProjectorId), 0).r;
      toonTexel.a *= toonOpacity;
      // Clipped to a soft mask: the pattern fades across the mask's edge.
      if (texelFetch(toonProjectors, ivec2(4, toonProjectorId), 0).g >= 0.5)
      {
        toonTexel.a *= toonMaskCoverage;
      }
      // Keyline: where the pattern's alpha within a small radius (the rim texture: the most
      // alpha 8 samples at that radius find) exceeds its alpha here, a dark shade of the
      // tone, when the automatic colour would not read against it.
      float toonKeyline = toonNeedsKeyline(toonColor);
      float toonRim = toonOpacity * textureLod(toonPatternRim, toonUV, 0.0).r;
      toonColor = mix(toonColor, toonKeylineColor(toonColor),
        toonKeyline * clamp(toonRim - toonTexel.a, 0.0, 1.0));
      toonColor = mix(toonColor, toonHighlightColor * toonTexel.rgb, toonTexel.a);
    }
  }
