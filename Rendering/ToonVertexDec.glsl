//VTK::Light::Dec
// ToonHighlights (vertex stage): the mesh position in model coordinates for the projectors,
// the per-vertex label for the vertex mask and the projector picked for each vertex.
in float toonLabel;
in float toonProjector;
out vec4 toonPositionMCVSOutput;
out float toonSpecularVSOutput;
flat out float toonProjectorVSOutput;
