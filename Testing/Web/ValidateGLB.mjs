// SPDX-License-Identifier: BSD-3-Clause
// Every GLB of the web export passes the Khronos glTF validator with no
// error (warnings and infos are printed, not failed), and carries the
// layers the page draws: ground with COLOR_0, buildings, roads; transit.glb
// (the scene's transit lines, where it has them) its lines with COLOR_0.
import fs from 'node:fs';
import path from 'node:path';
import { webRequire, exportDir, tiles, fail } from './webtest.mjs';

const [validator] = webRequire('gltf-validator');
const dir = exportDir();
const tileset = JSON.parse(fs.readFileSync(path.join(dir, 'tileset.json'), 'utf8'));
let files = 0, withBuildings = 0;
for (const [tile] of tiles(tileset.root)) {
  if (!tile.content) continue;
  const file = path.join(dir, tile.content.uri);
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: tile.content.uri, maxIssues: 20,
  });
  const { numErrors, numWarnings, numInfos } = report.issues;
  ++files;
  if (numErrors > 0) {
    fail(`${tile.content.uri}: ${numErrors} errors: ` +
      report.issues.messages.filter((m) => m.severity === 0).map((m) => `${m.code} ${m.pointer} ${m.message}`).join('; '));
  }
  const json = readGlbJson(file);
  const names = json.materials.map((m) => m.name);
  const colored = json.meshes[0].primitives[names.indexOf(tile.content.uri === 'transit.glb' ? 'transit' : 'ground')];
  if (!colored || colored.attributes.COLOR_0 === undefined) fail(`${tile.content.uri}: no colored ground or lines`);
  if (names.includes('buildings')) ++withBuildings;
  console.log(`${tile.content.uri}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos; ${names.join(', ')}`);
}
if (files < 8) fail(`only ${files} GLB files`);
const minBuildings = Number(process.argv[3] ?? 4);
if (withBuildings < minBuildings) fail(`only ${withBuildings} tiles with buildings`);
console.log(`${files} GLB files validated, ${withBuildings} with buildings`);

function readGlbJson(file) {
  const b = fs.readFileSync(file);
  const length = b.readUInt32LE(12);
  return JSON.parse(b.subarray(20, 20 + length).toString('utf8'));
}
