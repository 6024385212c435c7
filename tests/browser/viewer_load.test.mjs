// The control loop while three pages watch, beside no page, in the same run: the viewer reads
// the per-tick copies and the simulator's state, and never makes the loop wait; both windows'
// figures are printed. The simulator has
// the first CPU, the viewer and the browsers (at nice 19) the second, as the browsers would be on
// another computer: Chromium renders in software here and would otherwise take the loop's core,
// which says nothing of the viewer.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { after, before, test } from 'node:test';

import { launchBrowser, openViewer } from '../../viewer/tools/browser.mjs';
import { coshell, sleep, startNaming, startSimulator, startViewer, workdir } from './harness.mjs';

const dir = workdir('sot-viewer-load-');
const timing = `${dir}/timing.txt`;
const kPeriod = 0.005;
let naming, simulator, viewer, browser;

before(async () => {
  naming = await startNaming(dir);
  simulator = await startSimulator(naming.address, dir, { duration: 40, timing, cpus: '0' });
  viewer = await startViewer(dir, ['--naming', naming.address], { cpus: '1' });
});

after(async () => {
  await browser?.close();
  for (const p of [viewer, simulator, naming?.process]) await p?.stop();
});

async function robotTime() {
  return Number((await coshell(naming.address, 'get OpenHRP.time')).trim());
}

async function untilRobotTime(t) {
  while ((await robotTime()) < t) await sleep(100);
}

function percentile(values, p) {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor((p / 100) * sorted.length))];
}

test('three pages watching leave the control loop within its period', async () => {
  await untilRobotTime(10);
  browser = await launchBrowser({ niceness: 19, cpus: '1' });
  const pages = await Promise.all([0, 1, 2].map(() => openViewer(browser, viewer.url, { timeout: 60000 })));
  const watching = (await robotTime()) + 1;
  assert.ok(watching < 29, `the pages took until t = ${watching} s to open`);
  await untilRobotTime(watching + 8);
  const received = await Promise.all(pages.map((p) => p.evaluate(() => window.sotViewer.framesReceived)));
  await browser.close();
  browser = null;
  assert.equal(await simulator.exited, 0, simulator.output());

  // One line per control period, in order: input + control + output, then the period itself, µs.
  const lines = fs.readFileSync(timing, 'utf8').trim().split('\n').map((line) => line.split(' ').map(Number));
  const window = (from, to, k) => lines.filter((_, i) => (i + 1) * kPeriod >= from && (i + 1) * kPeriod < to)
    .map((line) => line[k]);
  const [computeNone, computeThree] = [window(2, 10, 0), window(watching, watching + 8, 0)];
  const [periodNone, periodThree] = [window(2, 10, 1), window(watching, watching + 8, 1)];
  assert.ok(computeNone.length > 1500 && computeThree.length > 1500);
  const figures = (values) => `p50 ${percentile(values, 50)} p99 ${percentile(values, 99)} max ${Math.max(...values)} us`;
  console.log(`input+control+output: no page ${figures(computeNone)}; three pages ${figures(computeThree)}`);
  console.log(`period: no page ${figures(periodNone)}; three pages ${figures(periodThree)}; frames received ${received}`);
  // The pages slow the computation down from the other core (shared caches: p99 two to eight
  // times as long here, and once a 7 ms period among 1600; see docs/viewer.md), and the period's
  // p99 is the simulator's own (its physics steps), so neither is held to 5 %: a period may
  // overrun its 5 ms once in a window, no more, and the p99 stays under half the period.
  const overruns = (values) => values.filter((us) => us >= 5000).length;
  assert.equal(overruns(computeNone), 0, `periods over 5 ms with no page: ${overruns(computeNone)}`);
  assert.ok(overruns(computeThree) <= 1, `periods over 5 ms with three pages: ${overruns(computeThree)}`);
  assert.ok(percentile(computeThree, 99) < 2500, 'the computation took half the period at p99');
  for (const count of received) assert.ok(count > 300, `a page received ${count} frames in 8 s`);
});
