// Ray-cast capsule with analytic edge coverage: alpha is the fraction of the
// pixel the surface covers, estimated from the ray's distance to the axis, so
// edges are smooth without multisampling and thin cables stay continuous.
#version 330 core

flat in vec3 vA;
flat in vec3 vB;
flat in float vRadius;
flat in vec4 vColour;
flat in float vFlat;

uniform mat4 uProjection;
uniform vec2 uViewportOrigin;  // pixels, bottom-left of the panel
uniform vec2 uViewportSize;
uniform vec2 uHalfExtent;
uniform int uOrthographic;
uniform vec3 uKeyLight;        // view space, towards the light
uniform vec3 uFillLight;

out vec4 fragColour;

void main() {
  vec2 ndc = (gl_FragCoord.xy - uViewportOrigin) / uViewportSize * 2.0 - 1.0;
  vec3 ro, rd;
  if (uOrthographic == 1) {
    ro = vec3(ndc * uHalfExtent, 0.0);
    rd = vec3(0.0, 0.0, -1.0);
  } else {
    ro = vec3(0.0);
    rd = normalize(vec3(ndc * uHalfExtent, -1.0));
  }
  float r = vRadius;
  vec3 ba = vB - vA, oa = ro - vA;
  float baba = dot(ba, ba), bard = dot(ba, rd), baoa = dot(ba, oa), rdoa = dot(rd, oa);

  // Closest approach of the ray (ro + t rd) to the segment (vA + s ba).
  float den = baba - bard * bard;
  float s = den > 1e-9 * baba ? clamp((baoa - rdoa * bard) / den, 0.0, 1.0) : 0.0;
  if (baba <= 0.0) s = 0.0;
  float t = s * bard - rdoa;
  vec3 p = ro + t * rd;
  vec3 q = vA + s * ba;
  float dist = length(p - q);
  float pixel = 2.0 * uHalfExtent.y / uViewportSize.y * (uOrthographic == 1 ? 1.0 : -p.z);
  float coverage = clamp((r - dist) / pixel + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;

  // Surface point: ray-capsule intersection when the ray hits, else the
  // silhouette point nearest the ray (the anti-aliasing fringe).
  vec3 hit = p;
  vec3 normal = dist > 0.0 ? (p - q) / dist : vec3(0.0, 0.0, 1.0);
  if (dist < r) {
    bool found = false;
    float y = 0.0;
    if (baba > 0.0 && den > 1e-9 * baba) {
      float a = den;
      float b = baba * rdoa - baoa * bard;
      float c = baba * dot(oa, oa) - baoa * baoa - r * r * baba;
      float h = b * b - a * c;
      if (h >= 0.0) {
        float th = (-b - sqrt(h)) / a;
        y = baoa + th * bard;
        if (y > 0.0 && y < baba) {
          hit = ro + th * rd;
          normal = (oa + th * rd - ba * (y / baba)) / r;
          found = true;
        }
      }
    } else {
      y = s > 0.5 ? baba : 0.0;
    }
    if (!found) {
      vec3 oc = y <= 0.0 ? oa : ro - vB;
      float b = dot(rd, oc);
      float c = dot(oc, oc) - r * r;
      float h = b * b - c;
      if (h >= 0.0) {
        float th = -b - sqrt(h);
        hit = ro + th * rd;
        normal = (oc + th * rd) / r;
      }
    }
  }

  vec3 colour = vColour.rgb;
  if (vFlat < 1.0) {
    vec3 n = normalize(normal);
    vec3 v = -rd;
    float key = max(dot(n, uKeyLight), 0.0);
    float fill = max(dot(n, uFillLight), 0.0);
    float spec = pow(max(dot(n, normalize(uKeyLight + v)), 0.0), 48.0);
    vec3 lit = colour * (0.38 + 0.52 * key + 0.18 * fill) + vec3(0.22 * spec);
    colour = mix(lit, colour, vFlat);
  }
  vec4 clip = uProjection * vec4(hit, 1.0);
  gl_FragDepth = clamp(clip.z / clip.w * 0.5 + 0.5, 0.0, 1.0);
  fragColour = vec4(colour, vColour.a * coverage);
}
