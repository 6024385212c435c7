// Headless Chromium for the viewer's tests and screenshots.
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

export const CHROMIUM = '/usr/bin/chromium';

// WebGL without a GPU: ANGLE on SwiftShader, which Chromium only allows with
// --enable-unsafe-swiftshader. The machine has no network, so everything that
// would phone home at start-up stays off.
export const CHROMIUM_ARGS = [
  '--headless=new',
  '--no-sandbox',
  '--disable-gpu',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--ignore-gpu-blocklist',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-domain-reliability',
  '--disable-client-side-phishing-detection',
];

// A Chromium at the given niceness and on the given CPUs (taskset's list, e.g. "1"), for
// measurements where it shares the machine with the control loop: a wrapper script that execs it.
function confinedChromium(niceness, cpus) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'sot-chromium-'));
  const wrapper = path.join(dir, 'chromium');
  const pin = cpus ? `taskset -c ${cpus} ` : '';
  fs.writeFileSync(wrapper, `#!/bin/sh\nexec ${pin}nice -n ${Number(niceness)} ${CHROMIUM} "$@"\n`, { mode: 0o755 });
  return wrapper;
}

// playwright-core gives each launch a fresh temporary user-data-dir and
// removes it on close (it refuses a --user-data-dir in args).
export async function launchBrowser({ timeout = 30000, niceness = 0, cpus = null } = {}) {
  return chromium.launch({
    executablePath: niceness || cpus ? confinedChromium(niceness, cpus) : CHROMIUM,
    headless: true,
    args: CHROMIUM_ARGS,
    timeout,
  });
}

// Opens url in a new page and waits until window.sotViewer.ready.
// Console errors and page errors are collected in page.viewerErrors.
export async function openViewer(browser, url, {
  width = 1280, height = 720, timeout = 30000,
} = {}) {
  const page = await browser.newPage({ viewport: { width, height } });
  page.viewerErrors = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') page.viewerErrors.push(msg.text());
  });
  page.on('pageerror', (err) => page.viewerErrors.push(String(err)));
  let response;
  try {
    response = await page.goto(url, { waitUntil: 'load', timeout });
  } catch (err) {
    throw new Error(`cannot open ${url}: ${err.message.split('\n')[0].replace(/^page\.goto: /, '')}`);
  }
  if (response && !response.ok()) throw new Error(`cannot open ${url}: HTTP ${response.status()}`);
  try {
    await page.waitForFunction(() => window.sotViewer?.ready === true, null,
      { timeout, polling: 100 });
  } catch (err) {
    const detail = page.viewerErrors.length
      ? `; page errors: ${page.viewerErrors.join(' | ')}` : '';
    throw new Error(`viewer at ${url} not ready after ${timeout} ms${detail}`);
  }
  return page;
}

// The page as the screen shows it: width, height and RGBA bytes, decoded from a PNG screenshot.
export async function screenshotImage(page) {
  return PNG.sync.read(await page.screenshot());
}
