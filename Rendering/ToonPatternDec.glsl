// Projected pattern highlights: the projectors' world-to-clip matrices, one row per texel,
// four texels per projector (row p of the texture is projector p).
uniform sampler2D toonProjectors;
uniform int toonProjectorCount;
uniform sampler2D toonPattern;
