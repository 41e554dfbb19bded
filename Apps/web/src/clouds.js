// SPDX-License-Identifier: BSD-3-Clause
// The scene's clouds: the exported density (clouds.bin, bytes, x fastest,
// over a box in the root's ENU frame) as a 3-D texture, ray-marched in a
// box's back faces: Beer-Lambert extinction of -ln(1 - opacity) per voxel
// at density 1 (the scene file's `opacity`, as MiniBay's cloud mapper), the
// sun's light through one step of density toward it, plus the ambient.
import * as THREE from 'three';

const vertexShader = `
out vec3 vWorld;
void main() {
  vec4 world = modelMatrix * vec4(position, 1.0);
  vWorld = world.xyz;
  gl_Position = projectionMatrix * viewMatrix * world;
}`;

const fragmentShader = `
precision highp sampler3D;
uniform sampler3D density;
uniform vec3 boxMin, boxMax, sunDirection, sunColor;
uniform float extinction, ambient, shadowLength;
in vec3 vWorld;
out vec4 cloudColor;
void main() {
  vec3 ro = cameraPosition, rd = normalize(vWorld - cameraPosition);
  vec3 t0 = (boxMin - ro) / rd, t1 = (boxMax - ro) / rd;
  vec3 tmin = min(t0, t1), tmax = max(t0, t1);
  float tn = max(max(tmin.x, tmin.y), max(tmin.z, 0.0));
  float tf = min(min(tmax.x, tmax.y), tmax.z);
  if (tf <= tn) discard;
  const int STEPS = 96;
  float dt = (tf - tn) / float(STEPS);
  float transmittance = 1.0;
  vec3 light = vec3(0.0);
  vec3 size = boxMax - boxMin;
  for (int i = 0; i < STEPS; ++i) {
    vec3 p = ro + rd * (tn + (float(i) + 0.5) * dt);
    vec3 uvw = (p - boxMin) / size;
    float d = texture(density, uvw).r;
    if (d > 0.002) {
      float alpha = 1.0 - exp(-extinction * d * dt);
      float toward = texture(density, uvw + sunDirection * shadowLength / size).r;
      float lit = ambient + (1.0 - ambient) * exp(-extinction * toward * shadowLength);
      light += transmittance * alpha * lit * sunColor;
      transmittance *= 1.0 - alpha;
      if (transmittance < 0.01) break;
    }
  }
  cloudColor = vec4(light, 1.0 - transmittance);
}`;

/// The clouds' mesh (a box drawn from inside out), or null when the scene has none.
export async function makeClouds(scene, base) {
  const c = scene.clouds;
  if (!c) return null;
  const bytes = new Uint8Array(await (await fetch(new URL(c.uri, base))).arrayBuffer());
  const [nx, ny, nz] = c.dimensions;
  if (bytes.length !== nx * ny * nz) throw new Error(`${c.uri}: ${bytes.length} bytes for ${nx}x${ny}x${nz}`);
  const texture = new THREE.Data3DTexture(bytes, nx, ny, nz);
  texture.format = THREE.RedFormat;
  texture.minFilter = texture.magFilter = THREE.LinearFilter;
  texture.unpackAlignment = 1;
  texture.needsUpdate = true;
  const min = new THREE.Vector3().fromArray(c.min), max = new THREE.Vector3().fromArray(c.max);
  const material = new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3,
    vertexShader,
    fragmentShader,
    uniforms: {
      density: { value: texture },
      boxMin: { value: min },
      boxMax: { value: max },
      sunDirection: { value: new THREE.Vector3().fromArray(scene.sun.direction).normalize() },
      sunColor: { value: new THREE.Color().setRGB(...scene.sun.color, THREE.SRGBColorSpace)
        .multiplyScalar(scene.sun.intensity) },
      extinction: { value: -Math.log(1 - Math.min(c.opacity, 0.999)) / c.voxelSize },
      ambient: { value: scene.sun.ambient },
      shadowLength: { value: 4 * c.voxelSize },
    },
    side: THREE.BackSide,
    transparent: true,
    depthTest: false,
    depthWrite: false,
    blending: THREE.CustomBlending,
    blendSrc: THREE.OneFactor,
    blendDst: THREE.OneMinusSrcAlphaFactor,
  });
  const box = new THREE.Mesh(new THREE.BoxGeometry(1, 1, 1), material);
  box.scale.subVectors(max, min);
  box.position.addVectors(min, max).multiplyScalar(0.5);
  box.renderOrder = 10;
  box.frustumCulled = false;
  return box;
}
