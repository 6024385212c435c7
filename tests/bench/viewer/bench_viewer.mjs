// bench_viewer [--seconds N]: sot-viewer observing the case study's graph (omniNames, sot-simulator
// with the SoT at wall time), in two windows of N simulated seconds each (default 60):
//   1. no browser: a plain WebSocket client (no rendering) takes the frames — the reference;
//   2. one page in headless Chromium (software WebGL).
// For each: the latency from the viewer's reading of the simulator's state to the frame's arrival
// (p50, p99), the frames received per second, the page's rendered frames per second, and the
// viewer's CPU use (user + system time over wall time). Every figure is measured in this run.
import fs from 'node:fs';

import { launchBrowser, openViewer } from '../../../viewer/tools/browser.mjs';
import { coshell, sleep, startNaming, startSimulator, startViewer, workdir } from '../../browser/harness.mjs';

const args = process.argv.slice(2);
const seconds = args[0] === '--seconds' ? Number(args[1]) : 60;
if (!(seconds >= 5)) {
  console.error('usage: bench_viewer [--seconds N]   (N >= 5 simulated seconds per window)');
  process.exit(2);
}

const dir = workdir('sot-bench-viewer-');
const naming = await startNaming(dir);
const simulator = await startSimulator(naming.address, dir, { duration: 2 * seconds + 60 });
const viewer = await startViewer(dir, ['--naming', naming.address]);

// CPU seconds of a process so far (utime + stime).
function cpuSeconds(pid) {
  const fields = fs.readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1].split(' ');
  return (Number(fields[11]) + Number(fields[12])) / 100;
}

function percentile(values, p) {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor((p / 100) * sorted.length))];
}

async function robotTime() {
  return Number((await coshell(naming.address, 'get OpenHRP.time')).trim());
}

// Runs `during` for `seconds` of robot time; returns what it measured and the viewer's CPU use.
async function window(during) {
  const start = await robotTime();
  const wallStart = Date.now();
  const cpuStart = cpuSeconds(viewer.pid);
  const measured = await during(async () => {
    while ((await robotTime()) < start + seconds) await sleep(200);
  });
  const wall = (Date.now() - wallStart) / 1000;
  return { ...measured, wall, cpu: (100 * (cpuSeconds(viewer.pid) - cpuStart)) / wall };
}

const wsUrl = viewer.url.replace(/^http/, 'ws') + 'ws';
const plain = await window(async (wait) => {
  const latencies = [];
  const socket = new WebSocket(wsUrl);
  socket.binaryType = 'arraybuffer';
  socket.onmessage = (event) => {
    if (typeof event.data === 'string') return;
    latencies.push(performance.timeOrigin + performance.now() - new Float64Array(event.data)[3]);
  };
  await wait();
  socket.close();
  return { latencies, fps: null };
});

const browser = await launchBrowser();
const page = await openViewer(browser, viewer.url, { timeout: 60000 });
const chromium = await window(async (wait) => {
  const fpsSamples = [];
  const before = await page.evaluate(() => window.sotViewer.latencies().length);
  let done = false;
  const sampling = (async () => {
    while (!done) {
      fpsSamples.push(await page.evaluate(() => window.sotViewer.fps()));
      await sleep(1000);
    }
  })();
  await wait();
  done = true;
  await sampling;
  const all = await page.evaluate(() => window.sotViewer.latencies());
  // The page keeps the last 6000; those of this window are the newest ones.
  const received = await page.evaluate(() => window.sotViewer.framesReceived);
  return { latencies: all.slice(Math.max(0, all.length - (received - before))), fps: fpsSamples };
});
await browser.close();

for (const p of [viewer, simulator, naming.process]) await p.stop();

const line = (name, w) => {
  const perSecond = w.latencies.length / w.wall;
  const fps = w.fps ? ` ${percentile(w.fps, 50).toFixed(0)} rendered/s (median of 1 s samples),` : '';
  return `${name.padEnd(34)} latency p50 ${percentile(w.latencies, 50).toFixed(2)} ms p99 ` +
    `${percentile(w.latencies, 99).toFixed(2)} ms, ${perSecond.toFixed(1)} frames/s received,${fps} ` +
    `viewer CPU ${w.cpu.toFixed(1)} %`;
};
console.log(`bench_viewer: ${seconds} s of robot time per window, frames at the viewer's 50 Hz`);
console.log(line('no browser (plain WebSocket client)', plain));
console.log(line('one page in headless Chromium', chromium));
console.log(`ratio: latency p50 ${(percentile(chromium.latencies, 50) / percentile(plain.latencies, 50)).toFixed(2)}x, ` +
  `viewer CPU ${(chromium.cpu / plain.cpu).toFixed(2)}x the no-browser run`);
