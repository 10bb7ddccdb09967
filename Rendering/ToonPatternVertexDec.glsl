// Projected pattern highlights (vertex stage): the projectors' world-to-clip matrices, one
// row per texel, then the pattern's opacity and whether it is clipped to the highlight mask:
// five texels per projector (row p of the texture is projector p). Each vertex fetches its
// own projector's and passes it on flat, so that a fragment gets its provoking vertex's
// projector (the one its flat projector id named before) without fetching it: a software
// rasterizer (Mesa llvmpipe) runs every branch of the fragment shader for every fragment.
uniform sampler2D toonProjectors;
uniform int toonProjectorCount;
// Where this block's projectors start (composite data: the blocks' projectors follow each other).
uniform int toonProjectorOffset;
flat out vec4 toonProjectorRow0VSOutput;
flat out vec4 toonProjectorRow1VSOutput;
flat out vec4 toonProjectorRow2VSOutput;
flat out vec4 toonProjectorRow3VSOutput;
// r: the pattern's opacity; g: clipped to the highlight mask (>= 0.5); a: 1 where the
// vertex has a projector, 0 where it has none.
flat out vec4 toonProjectorStyleVSOutput;
