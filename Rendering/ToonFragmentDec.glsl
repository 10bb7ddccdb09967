//VTK::Light::Dec
// ToonHighlights (fragment stage) declarations. Eq. (1) uses VTK's own material uniforms
// (ambientIntensity, diffuseIntensity, specularIntensity, specularPowerUniform: the actor's
// vtkProperty, as vtkHighlightClusterFilter reads it) and the renderer's lights in view
// coordinates (the view transform is rigid, so the values equal the filter's world ones).
in vec4 toonPositionMCVSOutput;
in float toonSpecularVSOutput;
flat in float toonProjectorVSOutput;
// Up to 8 lights; positional: position; directional: unit vector to the light.
uniform vec3 toonLightVC[8];
uniform float toonIl[8];
uniform vec3 toonLightTint; // the brightest light's colour
// Constants of this program (vtkToonShading rebuilds it when one changes): the scene's
// lights (LightLayout): toonLightCount and the mask toonLightPositional (bit l: light l is
// positional), so the loops over the lights unroll and each light's position or direction
// is chosen at compile time; toonSoftEdges (Softness above 0) and toonExplicitTones (a tone
// colour is set), whose code is left out without them.
//TOON::Constants
uniform int toonViewParallel;
uniform vec3 toonTones[16];
uniform int toonToneSet[16];
uniform float toonToneLevels[16];
uniform int toonToneCount;
// The highlight colour: explicit, or (automatic) the property's specular colour with a
// keyline where it would not stand out against the tone.
uniform vec3 toonHighlightColor;
uniform int toonHighlightAutomatic;
uniform float toonSpecularThreshold;
// Softness 0..1: 0 the hard edges of the paper; above 0 the highlight mask's edge and the
// tone bands' edges ramp over a pixel (antialiased) plus Softness times a share of the
// range (toonSoftEdge).
uniform float toonSoftness;
// Coverage of the edge at `edge` of a quantity `value`: a step at Softness 0; a smoothstep
// over half a pixel of `value` (fwidth, passed in: derivatives need uniform control flow)
// plus `soft` each side otherwise.
float toonSoftEdge(float value, float edge, float pixel, float soft)
{
  if (!toonSoftEdges || toonSoftness <= 0.0)
  {
    return value >= edge ? 1.0 : 0.0;
  }
  float width = 0.5 * pixel + toonSoftness * soft;
  return smoothstep(edge - width, edge + width, value);
}
float toonLuminance(vec3 color)
{
  return dot(color, vec3(0.2126, 0.7152, 0.0722));
}
// 1 where an automatic highlight colour is too close to the tone to be seen on its own.
float toonNeedsKeyline(vec3 tone)
{
  if (toonHighlightAutomatic == 0)
  {
    return 0.0;
  }
  return 1.0 - smoothstep(0.25, 0.4, abs(toonLuminance(toonHighlightColor) - toonLuminance(tone)));
}
// The keyline: a dark shade of the tone itself.
vec3 toonKeylineColor(vec3 tone)
{
  return 0.15 * tone;
}
