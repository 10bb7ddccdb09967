// Projected pattern highlights: the projectors' world-to-clip matrices, one row per texel,
// then the pattern's opacity and whether it is clipped to the highlight mask: five texels
// per projector (row p of the texture is projector p).
uniform sampler2D toonProjectors;
uniform int toonProjectorCount;
// Where this block's projectors start (composite data: the blocks' projectors follow each other).
uniform int toonProjectorOffset;
uniform sampler2D toonPattern;
// The keyline's reach around the pattern's shapes (vtkToonShading's PatternRim).
uniform sampler2D toonPatternRim;
// The frustum's square to the pattern's texture coordinates: (1, w / h) for a wide pattern,
// (h / w, 1) for a tall one, so that the pattern keeps its own aspect ratio.
uniform vec2 toonPatternAspect;
