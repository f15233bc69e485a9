// Starts Debian's Chromium headless through playwright-core (no browser download) and opens a
// page written by `asymov view`; shared by the browser tests and the still renderer.
//
// The node packages come from the folder `npm ci` filled: $ASYMOV_NODE_MODULES, else
// viewer/node_modules. The browser is $ASYMOV_CHROMIUM, else /usr/bin/chromium.
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
export const nodeModules = path.resolve(process.env.ASYMOV_NODE_MODULES ?? path.join(here, '..', 'node_modules'));
export const requireModule = createRequire(path.join(nodeModules, 'noop.js'));
export const chromiumPath = process.env.ASYMOV_CHROMIUM ?? '/usr/bin/chromium';

// The flags this machine's Chromium needs as root with a closed network, plus software WebGL.
const FLAGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--hide-scrollbars',
];

export function chromiumAvailable() {
  try {
    fs.accessSync(chromiumPath, fs.constants.X_OK);
    return true;
  } catch {
    return false;
  }
}

// Launches the browser with a fresh profile; returns {browser, close}.
export async function launch() {
  const { chromium } = requireModule('playwright-core');
  const profile = fs.mkdtempSync(path.join(process.env.TMPDIR ?? '/tmp', 'asymov-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: chromiumPath,
    headless: true,
    args: FLAGS,
    viewport: { width: 1280, height: 800 },
    deviceScaleFactor: 1,
  });
  return {
    context,
    async close() {
      await context.close();
      fs.rmSync(profile, { recursive: true, force: true });
    },
  };
}

// Opens `file` (a page of `asymov view`) from file://, records console errors and page errors,
// and waits until the page's hook says it is ready. Returns {page, errors}.
export async function openViewer(context, file, { width = 1280, height = 800 } = {}) {
  const page = await context.newPage();
  await page.setViewportSize({ width, height });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('request', (r) => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) errors.push(`network request: ${r.url()}`); });
  await page.goto(pathToFileURL(path.resolve(file)).href);
  await page.waitForFunction(() => window.asymovViewer?.ready === true || !document.getElementById('error').hidden, null, { timeout: 30000 });
  return { page, errors };
}
