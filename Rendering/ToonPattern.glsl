  // Projected pattern: the fragment's projector (picked per vertex, so border triangles
  // agree), accepted only inside its frustum and its depth range (clip z in [-1, 1]), so a
  // surface behind the highlight never receives the pattern; inside the highlight mask only
  // when the projector clips to it (the style's g).
  if (toonProjectorStyleVSOutput.a > 0.5 && (toonIsSpecular || toonProjectorStyleVSOutput.g < 0.5))
  {
    vec4 toonClip = vec4(dot(toonProjectorRow0VSOutput, toonPositionMCVSOutput),
      dot(toonProjectorRow1VSOutput, toonPositionMCVSOutput),
      dot(toonProjectorRow2VSOutput, toonPositionMCVSOutput),
      dot(toonProjectorRow3VSOutput, toonPositionMCVSOutput));
    vec3 toonNDC = toonClip.xyz / toonClip.w;
    vec2 toonUV = 0.5 * toonNDC.xy * toonPatternAspect + 0.5;
    if (toonClip.w > 0.0 && all(lessThanEqual(abs(toonNDC), vec3(1.0))) &&
      all(greaterThanEqual(toonUV, vec2(0.0))) && all(lessThanEqual(toonUV, vec2(1.0))))
    {
      vec4 toonTexel = textureLod(toonPattern, toonUV, 0.0);
      // The pattern fades in and out with its projector (temporal coherence).
      float toonOpacity = toonProjectorStyleVSOutput.r;
      toonTexel.a *= toonOpacity;
      // Clipped to a soft mask: the pattern fades across the mask's edge.
      if (toonProjectorStyleVSOutput.g >= 0.5)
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
