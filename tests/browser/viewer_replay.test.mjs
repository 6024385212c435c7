// sot-viewer --replay in headless Chromium: a run recorded by the simulator played back with no
// simulator; the frame shown at a time is the log's row of that time, forwards and back.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { after, before, test } from 'node:test';

import { launchBrowser, openViewer } from '../../viewer/tools/browser.mjs';
import { Process, readTrace, rowAt, sleep, startViewer, binary, source, workdir } from './harness.mjs';

const dir = workdir('sot-viewer-replay-');
let trace, viewer, browser, page;

before(async () => {
  // Six seconds of the case study's graph walking from the start, as fast as the machine goes.
  const log = `${dir}/trace.csv`;
  const script = `${dir}/walk.sot`;
  fs.writeFileSync(script, `run ${source('scripts/case-study.sot')}\npg.parsecmd :stepseq 0 -0.095 0 0.1 0.19 0\n`);
  const simulator = new Process([binary('bin/sot-simulator'), '--duration', '6', '--scene',
    source('simulator/scenes/case-study.scene'), '--log', log,
    '--controller', binary('lib/sot-openhrp-controller.so'), '--controller-option', `script=${script}`],
  dir, 'simulator');
  assert.equal(await simulator.exited, 0, simulator.output());
  trace = readTrace(log);
  viewer = await startViewer(dir, ['--replay', log]);
  browser = await launchBrowser();
  page = await openViewer(browser, viewer.url);
});

after(async () => {
  await browser?.close();
  await viewer?.stop();
});

const shown = () => page.evaluate(() => ({
  frame: window.sotViewer.frame(), joints: window.sotViewer.modelJoints(), replay: window.sotViewer.replay(),
}));

// Moves the timeline as a user drags it, and waits for the frame of that time.
async function scrubTo(t) {
  await page.evaluate((time) => {
    const slider = document.getElementById('timeline');
    slider.value = String(time);
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    slider.dispatchEvent(new Event('change', { bubbles: true }));
  }, t);
  for (let tries = 0; tries < 50; tries++) {
    const seen = await shown();
    if (seen.frame && Math.abs(seen.frame.time - t) < 0.0051) return seen;
    await sleep(100);
  }
  throw new Error(`the page never showed t = ${t}`);
}

function assertJointsOfTheLog(seen) {
  const row = rowAt(trace, seen.frame.time);
  assert.ok(row, `no row of the log at ${seen.frame.time}`);
  let worst = 0;
  for (const [name, angle] of Object.entries(seen.joints)) worst = Math.max(worst, Math.abs(angle - row[trace.column(name)]));
  assert.ok(worst < 1e-6, `joints differ from the log by ${worst} rad at ${seen.frame.time}`);
}

test('the replay page has its controls and the recording\'s length', async () => {
  assert.ok(await page.isVisible('#replay'));
  const { replay } = await shown();
  assert.ok(Math.abs(replay.duration - 6) < 1e-6, JSON.stringify(replay));
});

test('the frame shown at 5 s has the joints of the log at 5 s; scrubbing back works', async () => {
  await page.click('#play');  // playing from the start: pause
  assertJointsOfTheLog(await scrubTo(5));
  const back = await scrubTo(2);
  assertJointsOfTheLog(back);
  // The robot moved between the two: the check compares different postures.
  const at5 = rowAt(trace, 5), at2 = rowAt(trace, 2);
  const moved = trace.header.findIndex((name, c) => name.includes('JOINT') && Math.abs(at5[c] - at2[c]) > 1e-4);
  assert.ok(moved > 0, 'the log has the same posture at 2 and 5 s');
});

test('play goes on from where it is, at the chosen speed', async () => {
  const start = (await shown()).frame.time;
  await page.selectOption('#speed', '2');
  const state = (await shown()).replay;
  if (!state.playing) await page.click('#play');
  await sleep(1000);
  const later = (await shown()).frame.time;
  assert.ok(later - start > 1.2 && later - start < 3.5, `played ${later - start} s in 1 s at speed 2`);
});
