#!/usr/bin/env node
// node viewer/tools/screenshot.mjs URL OUT.png [--width 1280 --height 720] [--timeout S] [--at-time T] [--nice N]
// Opens the viewer, waits for it to be ready (and, with --at-time, for a frame of simulated time T
// or later) and one more rendered frame, writes the PNG. Chromium runs at nice N (default 19): it
// renders in software, beside the control loop when the system runs on the same machine.
import { launchBrowser, openViewer } from './browser.mjs';

const USAGE =
  'usage: node viewer/tools/screenshot.mjs URL OUT.png [--width 1280 --height 720] [--timeout S] [--at-time T] [--nice N]';

class UsageError extends Error {}

function parseArgs(argv) {
  const options = { width: 1280, height: 720, timeout: 30, 'at-time': 0, nice: 19 };
  const positional = [];
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    const name = arg.replace(/^--/, '');
    if (arg.startsWith('--') && name in options) {
      const value = Number(argv[++i]);
      const zeroAllowed = name === 'at-time' || name === 'nice';
      if (!(value > 0 || (zeroAllowed && value === 0))) throw new UsageError(`${arg} needs a positive number`);
      options[name] = value;
    } else if (arg.startsWith('--')) {
      throw new UsageError(`unknown option ${arg}`);
    } else {
      positional.push(arg);
    }
  }
  if (positional.length !== 2) throw new UsageError('URL and OUT.png are needed');
  [options.url, options.out] = positional;
  return options;
}

async function main() {
  const options = parseArgs(process.argv.slice(2));
  const timeout = options.timeout * 1000;
  const browser = await launchBrowser({ timeout, niceness: Math.min(19, Math.round(options.nice)) });
  try {
    const page = await openViewer(browser, options.url, {
      width: Math.round(options.width), height: Math.round(options.height), timeout,
    });
    if (options['at-time'] > 0) {
      try {
        await page.waitForFunction((t) => (window.sotViewer.frame()?.time ?? 0) >= t, options['at-time'],
          { timeout, polling: 100 });
      } catch {
        throw new Error(`no frame of t >= ${options['at-time']} s after ${options.timeout} s`);
      }
    }
    // ready is set in a frame callback before that frame renders; two more
    // callbacks make sure a frame with the posed model is on the canvas.
    await page.evaluate(() => new Promise((resolve) => {
      requestAnimationFrame(() => requestAnimationFrame(resolve));
    }));
    await page.screenshot({ path: options.out, timeout });
    if (page.viewerErrors.length) {
      console.error(`screenshot written, but the page logged errors:\n  ${page.viewerErrors.join('\n  ')}`);
    }
  } finally {
    await browser.close();
  }
}

main().catch((err) => {
  console.error(`screenshot: ${err.message}`);
  if (err instanceof UsageError) console.error(USAGE);
  process.exit(1);
});
