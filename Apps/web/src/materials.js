// SPDX-License-Identifier: BSD-3-Clause
// The tiles' materials, by the glTF material's name (ground, buildings,
// roads): MiniBay's styles (docs/stylized.md, the scene file's `style`) as
// three.js materials, with the scene file's parameters and defaults.
// - blinn-phong: Lambert diffuse plus a Blinn-Phong highlight on buildings;
// - cel: N·L quantized into four bands (thresholds, factors) through a
//   toon material's gradient map;
// - outline: the lit color darkened to the outline color where |N·V| falls
//   below range (smoothstep), injected into the Lambert shader;
// - pixel: blinn-phong drawn at 1/size resolution and scaled up unfiltered
//   (the page's renderer does that part, see main.js);
// - mask: buildings red, everything else black, unlit (the tests' masks).
// The edge style (a screen-space gradient of depth and normals) is drawn
// as blinn-phong: the page has no post-processing pass yet.
import * as THREE from 'three';

const CEL_DEFAULTS = { thresholds: [0.8, 0.5, 0.2], factors: [1, 0.75, 0.5, 0.3] };
const OUTLINE_DEFAULTS = { range: [0.2, 0.4], color: [0, 0, 0] };

/// The scene file's style (a name or { name, ...parameters }) as { name, ...parameters }.
export function parseStyle(style) {
  if (!style) return { name: 'blinn-phong' };
  return typeof style === 'string' ? { name: style } : { ...style };
}

/// A toon gradient map: texel u holds the factor of the band of N·L = 2u - 1.
function celRamp({ thresholds, factors }) {
  const n = 256, data = new Uint8Array(n);
  for (let i = 0; i < n; ++i) {
    const nl = (2 * (i + 0.5)) / n - 1;
    let band = thresholds.findIndex((t) => nl >= t);
    band = band < 0 ? thresholds.length : band;
    data[i] = Math.round(255 * Math.min(1, factors[band]));
  }
  const t = new THREE.DataTexture(data, n, 1, THREE.RedFormat);
  t.minFilter = t.magFilter = THREE.NearestFilter;
  t.needsUpdate = true;
  return t;
}

function outlineMaterial(params, style) {
  const { range, color } = { ...OUTLINE_DEFAULTS, ...style };
  const material = new THREE.MeshLambertMaterial(params);
  material.onBeforeCompile = (shader) => {
    shader.uniforms.outlineRange = { value: new THREE.Vector2(...range) };
    shader.uniforms.outlineColor = { value: new THREE.Color().setRGB(...color, THREE.SRGBColorSpace) };
    shader.fragmentShader = 'uniform vec2 outlineRange;\nuniform vec3 outlineColor;\n' +
      shader.fragmentShader.replace('#include <dithering_fragment>', `
        float nv = abs(dot(normalize(normal), normalize(vViewPosition)));
        gl_FragColor.rgb = mix(outlineColor, gl_FragColor.rgb, smoothstep(outlineRange.x, outlineRange.y, nv));
        #include <dithering_fragment>`);
  };
  material.customProgramCacheKey = () => `outline-${range}-${color}`;
  return material;
}

/// The material drawing a glTF material of a tile in `style` ({ name, ...parameters }).
export function styledMaterial(original, style) {
  const params = original.userData.original || {
    color: original.color.clone(),
    vertexColors: original.vertexColors,
    side: THREE.FrontSide,
  };
  let material;
  if (style.name === 'mask') {
    material = new THREE.MeshBasicMaterial({ color: original.name === 'buildings' ? 0xff0000 : 0x000000 });
  } else if (style.name === 'cel') {
    material = new THREE.MeshToonMaterial({ ...params, gradientMap: celRamp({ ...CEL_DEFAULTS, ...style }) });
  } else if (style.name === 'outline') {
    material = outlineMaterial(params, style);
  } else if (original.name === 'ground' || original.name === 'roads') {
    material = new THREE.MeshLambertMaterial(params);
  } else {
    material = new THREE.MeshPhongMaterial({ ...params, shininess: 20, specular: 0x222222 });
  }
  material.name = original.name;
  material.userData.original = params;
  if (original.name === 'roads') {
    // Roads lie just above the ground: pull them forward in depth.
    material.polygonOffset = true;
    material.polygonOffsetFactor = -2;
    material.polygonOffsetUnits = -4;
  }
  return material;
}

/// Replaces every mesh material under `root` (a tile's glTF scene).
export function restyle(root, style) {
  root.traverse((o) => {
    if (o.isMesh) {
      const old = o.material;
      o.material = styledMaterial(old, style);
      old.dispose();
    }
  });
}
