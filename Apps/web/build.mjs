// SPDX-License-Identifier: BSD-3-Clause
// Bundles the page into dist/ (index.html and one minified main.js).
import fs from 'node:fs';

let esbuild;
try {
  esbuild = await import('esbuild');
} catch {
  console.error('esbuild not found (run npm ci in Apps/web); skipping');
  process.exit(125);
}

fs.mkdirSync('dist', { recursive: true });
await esbuild.build({
  entryPoints: ['src/main.js'],
  bundle: true,
  minify: true,
  format: 'esm',
  target: 'es2020',
  outfile: 'dist/main.js',
  logLevel: 'warning',
});
fs.copyFileSync('index.html', 'dist/index.html');
console.log(`dist/main.js: ${(fs.statSync('dist/main.js').size / 1024).toFixed(0)} KiB`);
