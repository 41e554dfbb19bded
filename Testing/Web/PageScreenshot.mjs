// SPDX-License-Identifier: BSD-3-Clause
// The page (Apps/web/dist) in headless Chromium on software WebGL
// (SwiftShader), served with the export by a static server of this test:
// it loads the tiles the scene's camera needs, fetches nothing but the
// served files, and draws the scene's view at its size. The screenshot is
// written to argv[3] and compared with `minibay render` of the same scene
// (argv[4], TestMiniBayWebRenderMasks): water by its color class (blue
// over red and green) in the two pictures, buildings in the flat mask
// pictures of both (argv[3] and argv[4] with -mask: buildings red, the
// rest black, the page's "mask" style); each mask agrees within the stated
// intersection-over-union (MIN_IOU below). The cel style then shades the
// buildings in at most four bands (99 % of their pixels in four colors),
// where blinn-phong's shading is continuous.
// Skips (125) without node_modules, a built page or /usr/bin/chromium.
import fs from 'node:fs';
import path from 'node:path';
import { webRequire, exportDir, fail, serve, SKIP } from './webtest.mjs';

/// Least intersection-over-union of each class mask, page against render: the
/// page draws the same water, and the same buildings but for the level of
/// detail each viewer picks (its own screen-space error rule).
const MIN_IOU = { water: 0.9, buildings: 0.75 };

const [puppeteer, { PNG }] = webRequire('puppeteer-core', 'pngjs');
const dir = exportDir();
const shot = process.argv[3];
const reference = process.argv[4];
const webDir = process.env.MINIBAY_WEB_DIR;
const chromium = process.env.MINIBAY_CHROMIUM || '/usr/bin/chromium';
if (!fs.existsSync(path.join(webDir, 'dist', 'main.js')) || !fs.existsSync(chromium)) {
  console.error(`no ${webDir}/dist/main.js (npm run build) or no ${chromium}; skipping`);
  process.exit(SKIP);
}
const maskOf = (file) => file.replace(/\.png$/, '-mask.png');
const scene = JSON.parse(fs.readFileSync(path.join(dir, 'scene.json'), 'utf8'));
const [width, height] = scene.size;

const { server, base } = await serve(path.join(webDir, 'dist'), { '/data/': dir });
const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--ignore-gpu-blocklist', `--window-size=${width},${height}`],
});
let outside = 0;
try {
  const page = await browser.newPage();
  await page.setViewport({ width, height });
  await page.setRequestInterception(true);
  page.on('request', (r) => {
    if (r.url().startsWith(base)) r.continue();
    else { ++outside; console.error(`blocked: ${r.url()}`); r.abort(); }
  });
  page.on('console', (m) => console.log(`page: ${m.text()}`));
  const started = Date.now();
  await page.goto(`${base}/index.html?data=/data/&status=off`);
  await page.waitForFunction(() => window.minibay && (window.minibay.ready || window.minibay.error),
    { timeout: 90000, polling: 250 });
  const state = await page.evaluate(() => window.minibay);
  if (state.error) fail(`page: ${state.error}`);
  console.log(`${state.tilesLoaded} tiles loaded in ${((Date.now() - started) / 1000).toFixed(1)} s`);
  const canvas = await page.$('canvas');
  fs.mkdirSync(path.dirname(shot), { recursive: true });
  await canvas.screenshot({ path: shot });
  await page.evaluate(() => window.minibay.setStyle('mask'));
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await canvas.screenshot({ path: maskOf(shot) });
  await page.evaluate(() => window.minibay.setStyle('cel'));
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await canvas.screenshot({ path: shot.replace(/\.png$/, '-cel.png') });
} finally {
  await browser.close();
  server.close();
}
if (outside > 0) fail(`${outside} requests outside the served folder`);

// Classes: water is blue well over red and over green (the sky is paler and
// above the horizon, out of this view); in a mask picture buildings are red.
function classes(file) {
  const png = PNG.sync.read(fs.readFileSync(file));
  const mask = PNG.sync.read(fs.readFileSync(maskOf(file)));
  const n = png.width * png.height;
  const water = new Uint8Array(n), buildings = new Uint8Array(n);
  for (let i = 0; i < n; ++i) {
    const [r, g, b] = [png.data[4 * i], png.data[4 * i + 1], png.data[4 * i + 2]];
    water[i] = b > r + 25 && b > g + 5 && Math.max(r, g, b) < 235 ? 1 : 0;
    const [mr, mg, mb] = [mask.data[4 * i], mask.data[4 * i + 1], mask.data[4 * i + 2]];
    buildings[i] = mr > 128 && mg < 80 && mb < 80 ? 1 : 0;
  }
  return { width: png.width, height: png.height, water, buildings };
}
function iou(a, b) {
  let inter = 0, union = 0;
  for (let i = 0; i < a.length; ++i) { inter += a[i] & b[i]; union += a[i] | b[i]; }
  return union ? inter / union : 1;
}
// The cel style: the buildings (one base color) in at most four bands of
// light, against blinn-phong's continuous shading (the count that fails).
function buildingColors(file) {
  const png = PNG.sync.read(fs.readFileSync(file));
  const mask = PNG.sync.read(fs.readFileSync(maskOf(shot)));
  const counts = new Map();
  let n = 0;
  for (let i = 0; i < png.width * png.height; ++i) {
    if (!(mask.data[4 * i] > 128 && mask.data[4 * i + 1] < 80)) continue;
    const key = (png.data[4 * i] << 16) | (png.data[4 * i + 1] << 8) | png.data[4 * i + 2];
    counts.set(key, (counts.get(key) || 0) + 1);
    ++n;
  }
  const top4 = [...counts.values()].sort((a, b) => b - a).slice(0, 4).reduce((s, v) => s + v, 0);
  return { distinct: counts.size, top4: top4 / n };
}
const cel = buildingColors(shot.replace(/\.png$/, '-cel.png')), lit = buildingColors(shot);
console.log(`building pixels: cel ${cel.distinct} colors (4 most common: ${(100 * cel.top4).toFixed(2)} %), ` +
  `blinn-phong ${lit.distinct} colors (${(100 * lit.top4).toFixed(2)} %)`);
if (!(cel.top4 >= 0.99)) fail(`cel: four bands hold only ${(100 * cel.top4).toFixed(2)} % of the building pixels`);
if (!(lit.top4 < 0.99)) fail('blinn-phong shades the buildings in four colors or fewer');

if (reference && fs.existsSync(reference)) {
  const p = classes(shot), r = classes(reference);
  if (p.width !== r.width || p.height !== r.height) {
    fail(`page ${p.width}x${p.height} and render ${r.width}x${r.height} differ in size`);
  } else {
    for (const k of Object.keys(MIN_IOU)) {
      const value = iou(p[k], r[k]);
      const share = (m) => (100 * m.reduce((s, v) => s + v, 0) / m.length).toFixed(1);
      console.log(`${k}: IoU ${value.toFixed(3)} (page ${share(p[k])} %, render ${share(r[k])} % of the pixels)`);
      if (!(value >= MIN_IOU[k])) fail(`${k} masks: IoU ${value.toFixed(3)} < ${MIN_IOU[k]}`);
    }
  }
} else if (reference) {
  fail(`${reference}: no render to compare with`);
}
