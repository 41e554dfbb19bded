// SPDX-License-Identifier: BSD-3-Clause
// The tiles' materials, by the glTF material's name (ground, buildings,
// roads): MiniBay's styles as three.js materials. "blinn-phong" (default)
// is Lambert diffuse plus a Blinn-Phong highlight as in MiniBay's renderer;
// "cel" quantizes the light into bands (a gradient map); "mask" draws the
// buildings red and everything else black, unlit (the tests' building masks).
import * as THREE from 'three';

const celRamp = (() => {
  const data = new Uint8Array([70, 150, 255]);
  const t = new THREE.DataTexture(data, data.length, 1, THREE.RedFormat);
  t.minFilter = t.magFilter = THREE.NearestFilter;
  t.needsUpdate = true;
  return t;
})();

/// The material drawing a glTF material of a tile in `style`.
export function styledMaterial(original, style) {
  const params = original.userData.original || {
    color: original.color.clone(),
    vertexColors: original.vertexColors,
    side: THREE.FrontSide,
  };
  let material;
  if (style === 'mask') {
    material = new THREE.MeshBasicMaterial({ color: original.name === 'buildings' ? 0xff0000 : 0x000000 });
  } else if (style === 'cel') {
    material = new THREE.MeshToonMaterial({ ...params, gradientMap: celRamp });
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
