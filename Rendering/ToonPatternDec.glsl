// Projected pattern highlights (fragment stage): the provoking vertex's projector
// (ToonPatternVertexDec) and the pattern.
flat in vec4 toonProjectorRow0VSOutput;
flat in vec4 toonProjectorRow1VSOutput;
flat in vec4 toonProjectorRow2VSOutput;
flat in vec4 toonProjectorRow3VSOutput;
flat in vec4 toonProjectorStyleVSOutput;
uniform sampler2D toonPattern;
// The keyline's reach around the pattern's shapes (vtkToonShading's PatternRim).
uniform sampler2D toonPatternRim;
// The frustum's square to the pattern's texture coordinates: (1, w / h) for a wide pattern,
// (h / w, 1) for a tall one, so that the pattern keeps its own aspect ratio.
uniform vec2 toonPatternAspect;
