uniform float toonOutlineWidth;
uniform vec3 toonOutlineColor;
