//VTK::Light::Dec
// ToonHighlights (fragment stage) declarations. Eq. (1) uses the same coefficients as
// vtkHighlightClusterFilter, in view coordinates (the view transform is rigid, so the
// values equal the filter's world-coordinate ones).
in vec4 toonPositionMCVSOutput;
in float toonSpecularVSOutput;
flat in float toonProjectorVSOutput;
uniform vec3 toonLightVC;       // positional: position; directional: unit vector to the light
uniform int toonLightPositional;
uniform int toonViewParallel;
uniform vec3 toonTones[16];
uniform int toonToneCount;
uniform vec3 toonHighlightColor;
uniform float toonKa;
uniform float toonKd;
uniform float toonKs;
uniform float toonPower;
uniform float toonIa;
uniform float toonIl;
uniform float toonSpecularThreshold;
