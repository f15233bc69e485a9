// Renders a still PNG of a page written by `asymov view`, through the page itself, in Debian's
// headless Chromium (see scripts/render-still.sh for the options).
import fs from 'node:fs';

import { chromiumAvailable, chromiumPath, launch, openViewer } from './browser.mjs';

const usage = 'usage: render-still.mjs PAGE.html OUT.png [--time SECONDS] [--size WxH] [--roadmaps] [--no-paths] [--panel]';
const args = process.argv.slice(2);
const positional = [];
const options = { time: 0, width: 1200, height: 700, roadmaps: false, paths: true, panel: false };
for (let i = 0; i < args.length; ++i) {
  const a = args[i];
  if (a === '--time') options.time = Number(args[++i]);
  else if (a === '--size') {
    const m = /^(\d+)x(\d+)$/.exec(args[++i] ?? '');
    if (!m) { console.error(usage); process.exit(2); }
    options.width = Number(m[1]);
    options.height = Number(m[2]);
  } else if (a === '--roadmaps') options.roadmaps = true;
  else if (a === '--no-paths') options.paths = false;
  else if (a === '--panel') options.panel = true;
  else if (a.startsWith('--')) { console.error(`unknown option ${a}\n${usage}`); process.exit(2); }
  else positional.push(a);
}
if (positional.length !== 2 || !Number.isFinite(options.time)) { console.error(usage); process.exit(2); }
const [pageFile, outFile] = positional;
if (!fs.existsSync(pageFile)) { console.error(`render-still: no file ${pageFile}`); process.exit(3); }
if (!chromiumAvailable()) { console.error(`render-still: ${chromiumPath} not found (install Debian's chromium)`); process.exit(1); }

const browser = await launch();
try {
  const { page, errors } = await openViewer(browser.context, pageFile, { width: options.width, height: options.height });
  if (errors.length) throw new Error(`the page reported errors:\n${errors.join('\n')}`);
  await page.evaluate((o) => {
    if (!o.panel) document.getElementById('panel').style.display = 'none';
    document.getElementById('timeline').style.display = 'none';
    document.querySelectorAll('input[data-path]').forEach((i) => {
      if (i.checked !== o.paths) i.click();
    });
  }, options);
  // Let the page take its new size, then pose and render.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.evaluate((o) => {
    const v = window.asymovViewer;
    v.setRoadmapsVisible(o.roadmaps);
    if (v.duration > 0) v.setTime(o.time);
    v.render();
  }, options);
  const clip = options.panel ? undefined : await page.evaluate(() => window.asymovViewer.canvasBox());
  await page.screenshot({ path: outFile, clip });
  console.log(`render-still: ${outFile}`);
} finally {
  await browser.close();
}
