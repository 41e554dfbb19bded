// SPDX-License-Identifier: BSD-3-Clause
// The page ray-marches the exported clouds (clouds.bin as a 3-D texture) in
// headless Chromium: with the clouds on, between 1 % and 40 % of the view
// changes (by more than 24 levels in a channel) against the same frame with
// them off, the field of six cumulus ahead of the camera and not a veil over
// everything; nothing is fetched outside the served folder. The picture is
// written to argv[3] (and -off beside it). Skips (125) as PageScreenshot.mjs.
import fs from 'node:fs';
import path from 'node:path';
import { webRequire, exportDir, fail, serve, SKIP } from './webtest.mjs';

const [puppeteer, { PNG }] = webRequire('puppeteer-core', 'pngjs');
const dir = exportDir();
const shot = process.argv[3];
const off = shot.replace(/\.png$/, '-off.png');
const webDir = process.env.MINIBAY_WEB_DIR;
const chromium = process.env.MINIBAY_CHROMIUM || '/usr/bin/chromium';
if (!fs.existsSync(path.join(webDir, 'dist', 'main.js')) || !fs.existsSync(chromium)) {
  console.error(`no ${webDir}/dist/main.js (npm run build) or no ${chromium}; skipping`);
  process.exit(SKIP);
}
const [width, height] = JSON.parse(fs.readFileSync(path.join(dir, 'scene.json'), 'utf8')).size;
const { server, base } = await serve(path.join(webDir, 'dist'), { '/data/': dir });
const browser = await puppeteer.launch({ executablePath: chromium, headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'] });
let outside = 0;
try {
  const page = await browser.newPage();
  await page.setViewport({ width, height });
  await page.setRequestInterception(true);
  page.on('request', (r) => (r.url().startsWith(base) ? r.continue() : (++outside, r.abort())));
  page.on('console', (m) => { if (/error/i.test(m.text())) console.log(`page: ${m.text()}`); });
  await page.goto(`${base}/index.html?data=/data/&status=off`);
  await page.waitForFunction(() => window.minibay && (window.minibay.ready || window.minibay.error),
    { timeout: 90000, polling: 250 });
  const state = await page.evaluate(() => ({ error: window.minibay.error, clouds: window.minibay.hasClouds }));
  if (state.error) fail(`page: ${state.error}`);
  if (!state.clouds) fail('the page drew no clouds');
  const canvas = await page.$('canvas');
  fs.mkdirSync(path.dirname(shot), { recursive: true });
  await canvas.screenshot({ path: shot });
  await page.evaluate(() => window.minibay.setClouds(false));
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await canvas.screenshot({ path: off });
} finally {
  await browser.close();
  server.close();
}
if (outside > 0) fail(`${outside} requests outside the served folder`);
const a = PNG.sync.read(fs.readFileSync(shot)), b = PNG.sync.read(fs.readFileSync(off));
let changed = 0;
for (let i = 0; i < a.width * a.height; ++i) {
  const d = Math.max(...[0, 1, 2].map((c) => Math.abs(a.data[4 * i + c] - b.data[4 * i + c])));
  changed += d > 24 ? 1 : 0;
}
const share = changed / (a.width * a.height);
console.log(`clouds change ${(100 * share).toFixed(2)} % of the view`);
if (!(share >= 0.01 && share <= 0.4)) fail(`clouds change ${(100 * share).toFixed(2)} % of the view, not 1-40 %`);
