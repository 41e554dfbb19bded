// SPDX-License-Identifier: BSD-3-Clause
// MiniBay's web page: a scene exported by `minibay export SCENE.json --web
// DIR`, drawn by three.js and NASA-AMMOS's 3d-tiles-renderer. Query
// parameters: data (the export folder's URL, default "data/"), size (WxH,
// default the scene's), style (blinn-phong, cel, outline, pixel, mask;
// default the scene's), status (off: no status
// line). Nothing is fetched but
// the export folder. The scene's clouds (clouds.bin) are ray-marched
// (clouds.js). window.minibay.ready turns true once the tiles the
// view needs are loaded (the tests wait for it).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TilesRenderer } from '3d-tiles-renderer';
import { makeCamera, addLights, makeBackground } from './scene.js';
import { restyle, parseStyle } from './materials.js';
import { makeClouds } from './clouds.js';

const params = new URLSearchParams(location.search);
const base = new URL(params.get('data') || 'data/', location.href);
const status = document.getElementById('status');
if (params.get('status') === 'off') status.style.display = 'none';
window.minibay = { ready: false, error: null, tilesLoaded: 0 };

async function start() {
  const scene = await (await fetch(new URL('scene.json', base))).json();
  const [width, height] = (params.get('size') || scene.size.join('x')).split('x').map(Number);
  // The world's style, else the scene's default; ?style= names another.
  const style = params.get('style') ? { name: params.get('style') } : parseStyle(scene.worldStyle || scene.style);
  let current = style;
  // The pixel style: the picture drawn in blocks of `size` pixels.
  const block = style.name === 'pixel' ? Math.max(1, style.size || 10) : 1;

  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1 / block);
  renderer.setSize(width, height);
  renderer.domElement.style.imageRendering = 'pixelated';
  document.body.appendChild(renderer.domElement);

  const world = new THREE.Scene();
  world.background = makeBackground(scene);
  addLights(world, scene);
  const camera = makeCamera(scene, width, height);

  const tiles = new TilesRenderer(new URL('tileset.json', base).href);
  tiles.errorTarget = scene.maxScreenError || 2;
  // The root transform takes the tiles to ECEF; its inverse brings them back
  // to the root's east-north-up frame, the page's.
  const rootTransform = new THREE.Matrix4().fromArray(scene.transform);
  tiles.group.matrixAutoUpdate = false;
  tiles.group.matrix.copy(rootTransform).invert();
  tiles.group.matrixWorldNeedsUpdate = true;
  tiles.setCamera(camera);
  tiles.setResolution(camera, width, height); // the level of detail of the full size, in every style
  tiles.addEventListener('load-model', ({ scene: model }) => {
    restyle(model, current);
    window.minibay.tilesLoaded++;
  });
  tiles.addEventListener('load-error', ({ url, error }) => {
    window.minibay.error = `${url}: ${error}`;
  });
  world.add(tiles.group);
  const clouds = await makeClouds(scene, base);
  if (clouds) world.add(clouds);
  window.minibay.hasClouds = !!clouds;
  window.minibay.setClouds = (on) => { if (clouds) clouds.visible = on; };

  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.fromArray(scene.camera.lookAt.enu);
  controls.update();

  let quietFrames = 0;
  window.minibay.setStyle = (name) => { current = parseStyle(name); restyle(tiles.group, current); };
  renderer.setAnimationLoop(() => {
    controls.update();
    camera.updateMatrixWorld();
    tiles.update();
    renderer.render(world, camera);
    const loading = tiles.loadProgress < 1 || tiles.stats.downloading > 0 || tiles.stats.parsing > 0;
    quietFrames = loading ? 0 : quietFrames + 1;
    // Ready after a few frames with nothing left to load for this view.
    if (!window.minibay.ready && quietFrames > 5 && window.minibay.tilesLoaded > 0) {
      window.minibay.ready = true;
    }
    status.textContent = `${window.minibay.tilesLoaded} tiles loaded` + (loading ? ' …' : '');
  });
}

start().catch((e) => {
  window.minibay.error = String(e);
  status.textContent = String(e);
});
