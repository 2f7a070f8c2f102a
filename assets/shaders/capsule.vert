// Capsule impostor: one screen-aligned quad per member segment or node, just
// large enough to hold its projection plus an anti-aliasing fringe. The
// fragment shader ray-casts the exact surface.
#version 330 core

layout(location = 0) in vec2 aCorner;   // x: 0 at end a, 1 at end b; y: -1 or +1 across
layout(location = 1) in vec3 iA;
layout(location = 2) in vec3 iB;
layout(location = 3) in vec2 iRadius;   // world radius, minimum width in pixels
layout(location = 4) in vec4 iColour;
layout(location = 5) in float iFlat;

uniform mat4 uView;
uniform mat4 uProjection;
uniform vec2 uViewportSize;   // pixels
uniform vec2 uHalfExtent;     // view half extent at depth 1 (perspective) or in world units (ortho)
uniform int uOrthographic;

flat out vec3 vA;
flat out vec3 vB;
flat out float vRadius;
flat out vec4 vColour;
flat out float vFlat;

float pixel_size(float depth) {
  float per_unit = 2.0 * uHalfExtent.y / uViewportSize.y;
  return uOrthographic == 1 ? per_unit : per_unit * depth;
}

vec2 to_screen(vec3 p) {
  vec4 c = uProjection * vec4(p, 1.0);
  return (c.xy / c.w * 0.5 + 0.5) * uViewportSize;
}

void main() {
  vec3 A = (uView * vec4(iA, 1.0)).xyz;
  vec3 B = (uView * vec4(iB, 1.0)).xyz;
  float pa = pixel_size(-A.z), pb = pixel_size(-B.z);
  // A member thinner than iRadius.y pixels is drawn that wide (at its far end).
  float r = max(iRadius.x, 0.5 * iRadius.y * max(pa, pb));
  vA = A;
  vB = B;
  vRadius = r;
  vColour = iColour;
  vFlat = iFlat;

  vec2 sa = to_screen(A), sb = to_screen(B);
  vec2 d = sb - sa;
  float len = length(d);
  vec2 t = len > 1e-3 ? d / len : vec2(1.0, 0.0);
  vec2 n = vec2(-t.y, t.x);
  // Radius on screen, with room for perspective bulge and a 1.5 px fringe.
  float ra = r / pa * 1.05 + 1.5, rb = r / pb * 1.05 + 1.5;
  vec2 s = aCorner.x < 0.5 ? sa - t * ra + n * aCorner.y * ra
                           : sb + t * rb + n * aCorner.y * rb;
  gl_Position = vec4(s / uViewportSize * 2.0 - 1.0, 0.0, 1.0);
}
