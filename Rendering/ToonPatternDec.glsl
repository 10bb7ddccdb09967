// Projected pattern highlights: the projectors' world-to-clip matrices, one row per texel,
// then the pattern's opacity: five texels per projector (row p of the texture is projector p).
uniform sampler2D toonProjectors;
uniform int toonProjectorCount;
// Where this block's projectors start (composite data: the blocks' projectors follow each other).
uniform int toonProjectorOffset;
uniform sampler2D toonPattern;
