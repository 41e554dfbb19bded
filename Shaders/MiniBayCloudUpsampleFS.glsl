//VTK::System::Dec
// MiniBay clouds: composite the cloud layer (premultiplied RGBA, drawn at
// 1/pixelScale of the window's resolution) over the frame, upsampled with
// the opaque depth: where the four low-resolution texels around a pixel saw
// the same depth (within depthTolerance, relative), they are blended
// bilinearly; across an opaque edge the texel whose depth is nearest to the
// pixel's is taken, so that clouds do not bleed over the skyline or terrain.
// See vtkMiniBayCloudMapper (ReductionFactor, Accumulate).
//VTK::Output::Dec
in vec2 texCoord; // over the viewport, [0, 1]^2
uniform sampler2D cloudTex;   // lowSize texels, premultiplied color and alpha
uniform sampler2D depthTex;   // the window's opaque depth, viewport-sized
uniform ivec2 viewportSize;
uniform ivec2 lowSize;
uniform float pixelScale;
uniform vec2 clipRange;       // camera near and far distances
uniform int parallelProjection;
uniform float depthTolerance;

float EyeDepth(ivec2 pix)
{
  float z = texelFetch(depthTex, clamp(pix, ivec2(0), viewportSize - 1), 0).r;
  float n = clipRange.x, f = clipRange.y;
  if (parallelProjection == 1)
  {
    return n + z * (f - n);
  }
  return 2.0 * n * f / (f + n - (2.0 * z - 1.0) * (f - n));
}

void main()
{
  ivec2 p = ivec2(texCoord * vec2(viewportSize)); // the viewport pixel (texCoord at its center)
  if (pixelScale <= 1.0)
  {
    gl_FragData[0] = texelFetch(cloudTex, p, 0);
    return;
  }
  float dp = EyeDepth(p);
  vec2 u = (vec2(p) + 0.5) / pixelScale - 0.5;
  ivec2 i0 = ivec2(floor(u));
  vec2 fr = u - vec2(i0);
  vec4 sum = vec4(0.0);
  vec4 nearest = vec4(0.0);
  float bestDiff = 1e30;
  float maxDiff = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    ivec2 o = ivec2(k & 1, k >> 1);
    ivec2 q = clamp(i0 + o, ivec2(0), lowSize - 1);
    // The window pixel whose depth the low-resolution ray stopped at.
    float dq = EyeDepth(ivec2((vec2(q) + 0.5) * pixelScale));
    float w = (o.x == 1 ? fr.x : 1.0 - fr.x) * (o.y == 1 ? fr.y : 1.0 - fr.y);
    vec4 c = texelFetch(cloudTex, q, 0);
    sum += w * c;
    float diff = abs(dq - dp);
    maxDiff = max(maxDiff, diff);
    if (diff < bestDiff)
    {
      bestDiff = diff;
      nearest = c;
    }
  }
  gl_FragData[0] = maxDiff <= depthTolerance * dp ? sum : nearest;
}
