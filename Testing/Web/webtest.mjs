// SPDX-License-Identifier: BSD-3-Clause
// Shared by the node tests of the web export: Apps/web's packages (skip 125
// when `npm ci` has not run), the export folder, the tiles' files.
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const SKIP = 125;

/// require() from Apps/web (MINIBAY_WEB_DIR), or exit 125 naming what is missing.
export function webRequire(...names) {
  const webDir = process.env.MINIBAY_WEB_DIR ||
    path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../Apps/web');
  if (!fs.existsSync(path.join(webDir, 'node_modules'))) {
    console.error(`${webDir}/node_modules not found (run npm ci there); skipping`);
    process.exit(SKIP);
  }
  const require = createRequire(path.join(webDir, 'package.json'));
  return names.map((n) => require(n));
}

/// The export folder given on the command line, with its tileset.json (skip
/// when there is none: its export test skipped for want of data, or failed,
/// and ctest then reports this one as not run).
export function exportDir() {
  const dir = process.argv[2];
  if (!dir || !fs.existsSync(path.join(dir, 'tileset.json'))) {
    console.error(`${dir}: no tileset.json (the export tests write it); skipping`);
    process.exit(SKIP);
  }
  return dir;
}

/// Every tile of a tileset.json tree, depth first.
export function* tiles(tile, depth = 0) {
  yield [tile, depth];
  for (const child of tile.children || []) yield* tiles(child, depth + 1);
}

export function fail(message) {
  console.error(`FAIL: ${message}`);
  process.exitCode = 1;
}

/// A static file server of `root` on 127.0.0.1 (a free port); resolves to { server, base }.
export async function serve(root, extraRoots = {}) {
  const http = await import('node:http');
  const types = { '.json': 'application/json', '.glb': 'model/gltf-binary', '.html': 'text/html',
    '.js': 'text/javascript', '.png': 'image/png' };
  const server = http.createServer((req, res) => {
    const urlPath = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    let base = root, rel = urlPath;
    for (const [prefix, dir] of Object.entries(extraRoots)) {
      if (urlPath.startsWith(prefix)) { base = dir; rel = urlPath.slice(prefix.length - 1); }
    }
    const file = path.join(base, path.normalize(rel).replace(/^(\.\.[/\\])+/, ''));
    fs.readFile(file, (err, data) => {
      if (err) { res.writeHead(404); res.end(); return; }
      res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream' });
      res.end(data);
    });
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  return { server, base: `http://127.0.0.1:${server.address().port}` };
}
