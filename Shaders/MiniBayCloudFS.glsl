//VTK::System::Dec
// MiniBay cloud ray marcher (see vtkMiniBayCloudMapper). All positions are in
// the "local" frame: world coordinates shifted so that the bounding sphere's
// center is the origin (keeps float precision at scene-frame magnitudes).
// The CPU reference in Testing/Cxx/MiniBayCloudReference.h follows this file
// line by line; change both together. Every uniform below is set from
// minibay::CloudMarchParameters through one table (MiniBayCloudMarch.h,
// CloudMarchUniforms; TestMiniBayCloudMarch checks the two agree), the
// samplers by the mapper and the haze by vtkMiniBayAtmosphere.

uniform mat4 invViewProj;    // NDC -> local
uniform mat4 localToTex;     // local -> 3D texture coordinates
uniform vec2 viewportOrigin; // window pixels
uniform vec2 viewportSize;
uniform vec2 fragOrigin;     // window pixel of gl_FragCoord (0, 0) in the target drawn
uniform float pixelScale;    // window pixels per target pixel (1: full resolution)
uniform float radius;        // bounding sphere radius
uniform int useBox;          // 1: clip rays to the grid's box instead of the sphere
uniform vec3 texLo;          // the whole grid's box in texture coordinates (first and last voxel centers)
uniform vec3 texHi;
uniform vec3 pieceLo;        // the part drawn here (parallel: this rank's piece); samples
uniform vec3 pieceHi;        // outside it belong to another piece
uniform int clampToAlpha;    // 1: radiance <= 1 per sample, so color <= alpha (8-bit compositing)
uniform vec3 texSupportLo;    // the box grown by half a voxel: density is 0 beyond
uniform vec3 texSupportHi;
uniform float stepSize;      // world units
uniform int maxSteps;
uniform float alphaThreshold;
uniform float extinction;    // per world unit at density 1

uniform sampler3D densityTex;
uniform sampler3D occupancyTex; // 1 where a block of blockSize^3 trilinear cells reads a density > 0
uniform vec3 occupancyDims;
uniform vec3 gridDims;
uniform int blockSize;
uniform sampler2D depthTex;
uniform sampler2D noiseTex;
uniform int useDither;
uniform float ditherOffset;
uniform int noiseSize;

uniform int lightingMode;    // 0: density-drop lighting, 1: physically based
uniform vec3 sunDir;         // toward the sun, unit
uniform vec3 sunRadiance;    // color * intensity
uniform vec3 ambientRadiance;
uniform vec3 cloudColor;
uniform float lightOffset;   // world units
uniform float shadowDensityRange;
uniform int lightSteps;
uniform float lightMarchLength; // world units
uniform float forwardG;
uniform float backwardG;
uniform float forwardWeight;
uniform int scatterOctaves;
uniform float zLo;           // local z range of the grid's box (sky ambient gradient)
uniform float zHi;

// Haze (vtkMiniBayAtmosphere): each sample's radiance is mixed toward the haze
// color by its own distance, as surfaces are. hazeDensity 0: no haze.
uniform float hazeDensity;   // optical depth per world unit at z = 0
uniform vec3 hazeColor;
uniform float hazeFalloff;   // per world unit of height; 0: uniform haze
uniform vec3 hazeEye;        // camera position, local frame
uniform float hazeCenterZ;   // world z of the local frame's origin
uniform float hazeEyeZ;      // world z of the camera

//VTK::Output::Dec

const int MINIBAY_MAX_STEPS = 65536;
const int MINIBAY_MAX_LIGHT_STEPS = 64;
const int MINIBAY_MAX_OCTAVES = 8;
const float PI = 3.14159265358979;

vec3 applyHaze(vec3 radiance, vec3 p)
{
  if (hazeDensity <= 0.0)
  {
    return radiance;
  }
  float tau = hazeDensity * length(p - hazeEye);
  if (hazeFalloff > 0.0)
  {
    float kdz = hazeFalloff * (p.z + hazeCenterZ - hazeEyeZ);
    float m = abs(kdz) > 1e-4 ? (1.0 - exp(-kdz)) / kdz : 1.0 - 0.5 * kdz;
    tau *= exp(-hazeFalloff * hazeEyeZ) * m;
  }
  return mix(radiance, hazeColor, 1.0 - exp(-tau));
}

float density(vec3 p)
{
  // Trilinear, with zero outside the grid (texture border color 0).
  return texture(densityTex, (localToTex * vec4(p, 1.0)).xyz).r;
}

float hg(float g, float cosTheta)
{
  // Henyey-Greenstein, scaled by 4 pi so that the isotropic phase is 1.
  float d = 1.0 + g * g - 2.0 * g * cosTheta;
  return (1.0 - g * g) / (d * sqrt(d));
}

float phase(float cosTheta, float scale)
{
  return mix(hg(backwardG * scale, cosTheta), hg(forwardG * scale, cosTheta), forwardWeight);
}

vec3 sampleRadiance(vec3 p, float d, float cosTheta)
{
  if (lightingMode == 0)
  {
    // The density drop toward the sun is the lit fraction.
    float dl = density(p + lightOffset * sunDir);
    float lit = clamp((d - dl) / shadowDensityRange, 0.0, 1.0);
    return cloudColor * (ambientRadiance + sunRadiance * lit);
  }
  // Beer-Lambert toward the sun with a short march.
  float dt = lightMarchLength / float(lightSteps);
  float tau = 0.0;
  for (int j = 0; j < MINIBAY_MAX_LIGHT_STEPS; ++j)
  {
    if (j >= lightSteps)
    {
      break;
    }
    tau += density(p + (float(j) + 0.5) * dt * sunDir) * extinction * dt;
  }
  // Multiple scattering by octaves: each octave lets light through more easily
  // (b = 0.5), contributes less (a = 0.5) and scatters less forward (c = 0.5).
  float sun = 0.0;
  float a = 1.0;
  float b = 1.0;
  for (int o = 0; o < MINIBAY_MAX_OCTAVES; ++o)
  {
    if (o >= scatterOctaves)
    {
      break;
    }
    sun += a * exp(-b * tau) * phase(cosTheta, b);
    a *= 0.5;
    b *= 0.5;
  }
  float h = clamp((p.z - zLo) / max(zHi - zLo, 1e-6), 0.0, 1.0);
  vec3 sky = ambientRadiance * mix(0.5, 1.0, h);
  return cloudColor * (sunRadiance * sun + sky);
}

// Entry and exit t of the ray o + t v through the box [lo, hi] (texture space).
vec2 boxHit(vec3 o, vec3 v, vec3 lo, vec3 hi)
{
  // Avoid 0 * inf = NaN for rays parallel to a face.
  vec3 inv = 1.0 / mix(v, vec3(1e-30), lessThan(abs(v), vec3(1e-30)));
  vec3 ta = (lo - o) * inv;
  vec3 tb = (hi - o) * inv;
  vec3 tmin = min(ta, tb);
  vec3 tmax = max(ta, tb);
  return vec2(max(max(tmin.x, tmin.y), tmin.z), min(min(tmax.x, tmax.y), tmax.z));
}

void main()
{
  // The window position of this fragment (a reduced-resolution target covers
  // pixelScale x pixelScale window pixels per fragment).
  vec2 windowXY = viewportOrigin + (gl_FragCoord.xy - fragOrigin) * pixelScale;
  vec2 ndc = (windowXY - viewportOrigin) / viewportSize * 2.0 - 1.0;
  vec4 pn = invViewProj * vec4(ndc, -1.0, 1.0);
  vec4 pf = invViewProj * vec4(ndc, 1.0, 1.0);
  vec3 ro = pn.xyz / pn.w;
  vec3 rd = normalize(pf.xyz / pf.w - ro);

  // Rays stop at the opaque geometry already in the depth buffer.
  ivec2 pix = min(ivec2(windowXY - viewportOrigin), ivec2(viewportSize) - 1);
  float zs = texelFetch(depthTex, pix, 0).r;
  vec4 ps = invViewProj * vec4(ndc, 2.0 * zs - 1.0, 1.0);
  float tScene = dot(ps.xyz / ps.w - ro, rd);

  // The grid's support: beyond half a voxel outside its box the trilinear
  // density is exactly zero (border color 0).
  vec3 o = (localToTex * vec4(ro, 1.0)).xyz;
  vec3 v = (localToTex * vec4(rd, 0.0)).xyz;
  vec2 support = boxHit(o, v, texSupportLo, texSupportHi);

  float t0;
  float t1;
  float tStop;
  int first = 0;
  if (useBox == 0)
  {
    // |ro + t rd|^2 = R^2 with |rd| = 1: t^2 + 2 b t + c = 0.
    float b = dot(ro, rd);
    float c = dot(ro, ro) - radius * radius;
    float disc = b * b - c;
    if (disc < 0.0)
    {
      discard;
    }
    float s = sqrt(disc);
    t0 = max(-b - s, 0.0);
    t1 = min(-b + s, tScene);
    // Skip the steps before the support (they would sample zero), keeping the
    // sphere's step grid, and stop where the support ends: the same image as
    // marching the whole chord, at less cost.
    first = int(max(floor((support.x - t0) / stepSize), 0.0));
    tStop = min(t1, support.y);
  }
  else
  {
    vec2 box = boxHit(o, v, texLo, texHi);
    t0 = max(box.x, 0.0);
    t1 = min(box.y, tScene);
    tStop = t1;
  }
  // Samples sit at t0 + (i + jitter) stepSize (clamped to t1) on the whole
  // grid's lattice; this piece takes those inside its box [piece.x, piece.y)
  // (for a whole grid the support: only zero samples are left out).
  vec2 piece = boxHit(o, v, pieceLo, pieceHi);
  if (t1 <= t0 || min(tStop, piece.y) <= max(t0, piece.x) || first >= maxSteps)
  {
    discard;
  }

  float jitter = 0.5;
  if (useDither == 1)
  {
    jitter = fract(texelFetch(noiseTex, ivec2(mod(gl_FragCoord.xy, float(noiseSize))), 0).r +
      ditherOffset);
  }
  first = max(first, int(ceil((piece.x - t0) / stepSize - jitter)));

  float cosTheta = dot(rd, sunDir);
  vec3 color = vec3(0.0);
  float alpha = 0.0;
  int i = first;
  for (int iteration = 0; iteration < MINIBAY_MAX_STEPS; ++iteration)
  {
    float segStart = t0 + float(i) * stepSize;
    float ts = min(segStart + jitter * stepSize, t1);
    if (i >= maxSteps || segStart >= tStop || ts >= piece.y || alpha >= alphaThreshold)
    {
      break;
    }
    if (ts < piece.x)
    {
      ++i;
      continue;
    }
    float len = min(stepSize, t1 - segStart);
    vec3 p = ro + ts * rd;
    vec3 u = (localToTex * vec4(p, 1.0)).xyz;
    float d = texture(densityTex, u).r;
    int next = i + 1;
    if (d > 0.0)
    {
      float a = 1.0 - exp(-extinction * d * len);
      vec3 radiance = applyHaze(sampleRadiance(p, d, cosTheta), p);
      if (clampToAlpha == 1)
      {
        // At most white per sample: the accumulated color stays <= alpha, and
        // pieces blended apart still add up to the whole ray.
        radiance = min(radiance, vec3(1.0));
      }
      vec3 c = radiance * a;
      color += c * (1.0 - alpha);
      alpha += a * (1.0 - alpha);
    }
    else
    {
      // Empty-space skipping: in a block whose trilinear reads are all zero,
      // every sample is exactly zero; jump to the first sample past it.
      ivec3 block = ivec3(floor((u * gridDims + 0.5) / float(blockSize)));
      if (all(greaterThanEqual(block, ivec3(0))) && all(lessThan(vec3(block), occupancyDims)) &&
        texelFetch(occupancyTex, block, 0).r == 0.0)
      {
        vec3 lo = (vec3(block) * float(blockSize) - 0.5) / gridDims;
        vec3 hi = (vec3(block + 1) * float(blockSize) - 0.5) / gridDims;
        float tExit = boxHit(o, v, lo, hi).y;
        next = max(next, int(ceil((tExit - t0) / stepSize - jitter)));
      }
    }
    i = next;
  }
  if (alpha <= 0.0)
  {
    discard;
  }
  gl_FragData[0] = vec4(color, alpha);
}
