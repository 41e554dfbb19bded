// SPDX-License-Identifier: BSD-3-Clause
// The web export read by loaders.gl (vis.gl's 3D Tiles loader): the tileset
// parses, every tile's content parses as glTF with triangles, and the root
// transform puts the tileset where it belongs on WGS84. Independently of
// the exporter (the WGS84 formulas below, not GeographicLib): the root
// transform's origin is the scene origin's ECEF position within 0.01 m, and
// the bounding sphere loaders.gl derives (transform applied) is centred
// within 100 m horizontally of the root tiles' geographic centre, at a
// height between -50 and 400 m (the ground and the tallest buildings).
import fs from 'node:fs';
import path from 'node:path';
import { webRequire, exportDir, fail, serve } from './webtest.mjs';

const [core, tiles3d, tilesModule] = webRequire('@loaders.gl/core', '@loaders.gl/3d-tiles', '@loaders.gl/tiles');
const { load } = core;
const { Tiles3DLoader } = tiles3d;
const { Tileset3D } = tilesModule;
const dir = exportDir();
const scene = JSON.parse(fs.readFileSync(path.join(dir, 'scene.json'), 'utf8'));

// WGS84 (NIMA TR8350.2): a = 6378137 m, f = 1 / 298.257223563.
function ecef(lonDeg, latDeg, h) {
  const a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
  const lon = (lonDeg * Math.PI) / 180, lat = (latDeg * Math.PI) / 180;
  const n = a / Math.sqrt(1 - e2 * Math.sin(lat) ** 2);
  return [(n + h) * Math.cos(lat) * Math.cos(lon), (n + h) * Math.cos(lat) * Math.sin(lon),
    (n * (1 - e2) + h) * Math.sin(lat)];
}
function geodetic([x, y, z]) {
  // Bowring's iteration, converged to well under a millimetre in five steps.
  const a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
  const p = Math.hypot(x, y);
  let lat = Math.atan2(z, p * (1 - e2)), h = 0;
  for (let i = 0; i < 5; ++i) {
    const n = a / Math.sqrt(1 - e2 * Math.sin(lat) ** 2);
    h = p / Math.cos(lat) - n;
    lat = Math.atan2(z, p * (1 - (e2 * n) / (n + h)));
  }
  return [(Math.atan2(y, x) * 180) / Math.PI, (lat * 180) / Math.PI, h];
}
const tileLon = (x, z) => (x / 2 ** z) * 360 - 180;
const tileLat = (y, z) => (Math.atan(Math.sinh(Math.PI * (1 - (2 * y) / 2 ** z))) * 180) / Math.PI;

const { server, base } = await serve(dir);
const url = `${base}/tileset.json`;
const json = await load(url, Tiles3DLoader);
const tileset = new Tileset3D(json, { loadTiles: false });

// The root transform's translation: the scene origin on WGS84.
const t = json.root.transform;
const o = ecef(scene.origin.lon, scene.origin.lat, scene.origin.alt);
const offset = Math.hypot(t[12] - o[0], t[13] - o[1], t[14] - o[2]);
console.log(`root transform origin ${offset.toFixed(4)} m from the scene origin's ECEF`);
if (!(offset < 0.01)) fail(`root transform origin ${offset} m from the scene origin`);

// The bounding sphere centre against the root tiles' geographic centre.
const keys = json.root.children.map((c) => c.content.uri.match(/tiles\/(\d+)\/(\d+)\/(\d+)\.glb$/).slice(1).map(Number));
const west = Math.min(...keys.map(([z, x]) => tileLon(x, z))), east = Math.max(...keys.map(([z, x]) => tileLon(x + 1, z)));
const north = Math.max(...keys.map(([z, , y]) => tileLat(y, z))), south = Math.min(...keys.map(([z, , y]) => tileLat(y + 1, z)));
const centre = tileset.root.boundingVolume.center;
const [clon, clat, ch] = geodetic([centre.x ?? centre[0], centre.y ?? centre[1], centre.z ?? centre[2]]);
const expected = ecef((west + east) / 2, (north + south) / 2, ch);
const horizontal = Math.hypot(...[0, 1, 2].map((i) => [centre.x, centre.y, centre.z][i] - expected[i]));
console.log(`bounding sphere centre (${clon.toFixed(5)}, ${clat.toFixed(5)}, ${ch.toFixed(1)} m), ` +
  `${horizontal.toFixed(1)} m from the root tiles' centre (${((west + east) / 2).toFixed(5)}, ${((north + south) / 2).toFixed(5)})`);
if (!(horizontal < 100)) fail(`bounding sphere centre ${horizontal} m from the root tiles' centre`);
if (!(ch > -50 && ch < 400)) fail(`bounding sphere centre at height ${ch} m`);

// Every tile's content parses (loaders.gl's glTF through the 3D Tiles loader).
let parsed = 0, triangles = 0;
const stack = [tileset.root];
while (stack.length) {
  const tile = stack.pop();
  stack.push(...tile.children);
  if (!tile.contentUrl) continue;
  const content = await load(tile.contentUrl, Tiles3DLoader, { '3d-tiles': { loadGLTF: true } });
  const gltf = content.gltf;
  const prims = gltf?.meshes?.[0]?.primitives ?? [];
  const n = prims.reduce((s, p) => s + (p.indices?.value?.length ?? 0) / 3, 0);
  if (!(n > 0)) fail(`${tile.contentUrl}: no triangle parsed`);
  triangles += n;
  ++parsed;
}
console.log(`${parsed} tiles parsed by loaders.gl, ${triangles} triangles`);
const expectedTiles = scene.tiles;
if (parsed !== expectedTiles) fail(`${parsed} tiles parsed, ${expectedTiles} written`);
server.close();
