// SPDX-License-Identifier: BSD-3-Clause
// The exported scene.json in three.js terms: the camera, the sun, the sky.
// Every position is in the tileset root's east-north-up frame (meters, z up),
// where the page draws (the tiles group carries the inverse of the root
// transform, so ECEF never reaches the GPU's floats).
import * as THREE from 'three';

/// The scene's camera at its size: eye, look-at and vertical field of view.
export function makeCamera(scene, width, height) {
  const { eye, lookAt, fov } = scene.camera;
  const camera = new THREE.PerspectiveCamera(fov, width / height, 1, 400000);
  camera.up.set(0, 0, 1);
  camera.position.fromArray(eye.enu);
  const distance = camera.position.distanceTo(new THREE.Vector3().fromArray(lookAt.enu));
  camera.near = Math.max(0.5, distance / 1000);
  camera.far = Math.max(100000, distance * 50);
  camera.lookAt(new THREE.Vector3().fromArray(lookAt.enu));
  camera.updateProjectionMatrix();
  return camera;
}

/**
 * The sun as a directional light and the scene's ambient, scaled by pi so a
 * Lambert surface facing the sun gets color * intensity (three.js divides
 * the irradiance by pi; MiniBay's renderer does not).
 */
export function addLights(group, scene) {
  const { direction, color, intensity, ambient } = scene.sun;
  const sun = new THREE.DirectionalLight(new THREE.Color().setRGB(...color, THREE.SRGBColorSpace),
    intensity * Math.PI);
  sun.position.fromArray(direction).multiplyScalar(100000);
  group.add(sun, sun.target);
  group.add(new THREE.AmbientLight(0xffffff, ambient * Math.PI));
}

/// The sky: the scene's background gradient, top to bottom.
export function makeBackground(scene) {
  const canvas = document.createElement('canvas');
  canvas.width = 2;
  canvas.height = 256;
  const ctx = canvas.getContext('2d');
  const gradient = ctx.createLinearGradient(0, 0, 0, 256);
  const css = (c) => `rgb(${c.map((v) => Math.round(255 * v)).join(',')})`;
  gradient.addColorStop(0, css(scene.background.top));
  gradient.addColorStop(1, css(scene.background.bottom));
  ctx.fillStyle = gradient;
  ctx.fillRect(0, 0, 2, 256);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  return texture;
}
