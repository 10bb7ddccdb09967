//VTK::Light::Dec
// ToonHighlights (fragment stage) declarations. Eq. (1) uses the same coefficients as
// vtkHighlightClusterFilter, in view coordinates (the view transform is rigid, so the
// values equal the filter's world-coordinate ones).
in vec4 toonPositionMCVSOutput;
in float toonSpecularVSOutput;
flat in float toonProjectorVSOutput;
// Up to 8 lights; positional: position; directional: unit vector to the light.
uniform vec3 toonLightVC[8];
uniform int toonLightPositional[8];
uniform float toonIl[8];
uniform int toonLightCount;
uniform int toonViewParallel;
uniform vec3 toonTones[16];
uniform int toonToneCount;
uniform vec3 toonHighlightColor;
uniform float toonKa;
uniform float toonKd;
uniform float toonKs;
uniform float toonPower;
uniform float toonIa;
uniform float toonSpecularThreshold;
