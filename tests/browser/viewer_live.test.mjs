// sot-viewer in headless Chromium against the real system: omniNames, the simulator with the SoT
// (the case study's graph), the viewer. What the page shows is checked against the simulator's
// own log, the truth.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { launchBrowser, openViewer, screenshotImage } from '../../viewer/tools/browser.mjs';
import {
  coshell, readTrace, rowAt, sleep, startNaming, startSimulator, startViewer, workdir,
} from './harness.mjs';

const dir = workdir('sot-viewer-live-');
let naming, simulator, viewer, browser, page;

before(async () => {
  naming = await startNaming(dir);
  simulator = await startSimulator(naming.address, dir);
  viewer = await startViewer(dir, ['--naming', naming.address]);
  browser = await launchBrowser();
  page = await openViewer(browser, viewer.url);
});

after(async () => {
  await browser?.close();
  // SIGTERM: the viewer shuts down cleanly, with status 0.
  const viewerStatus = await viewer?.stop();
  for (const p of [simulator, naming?.process]) await p?.stop();
  assert.equal(viewerStatus, 0, viewer?.output());
});

// The page's model and the frame it was posed from, read in one go.
const shown = (p = page) => p.evaluate(() => ({
  frame: window.sotViewer.frame(),
  joints: window.sotViewer.modelJoints(),
  waist: window.sotViewer.modelWaist(),
}));

// The simulator's log row of the same instant, once it is written.
async function truthAt(t) {
  for (let tries = 0; tries < 40; tries++) {
    const trace = readTrace(simulator.trace);
    const row = rowAt(trace, t);
    if (row) return { trace, row };
    await sleep(100);
  }
  throw new Error(`no row at t = ${t} in ${simulator.trace}`);
}

function assertShowsTheSimulatedRobot({ frame, joints, waist }, { trace, row }) {
  let worst = 0;
  for (const [name, angle] of Object.entries(joints)) {
    const column = trace.column(name);
    assert.ok(column > 0, `joint ${name} is not in the simulator's log`);
    worst = Math.max(worst, Math.abs(angle - row[column]));
  }
  assert.equal(Object.keys(joints).length, 30);
  assert.ok(worst < 1e-6, `joints differ from the simulator's by up to ${worst} rad at t = ${frame.time}`);
  for (const [k, axis] of ['x', 'y', 'z'].entries()) {
    assert.ok(Math.abs(waist[k] - row[trace.column(`base_${axis}`)]) < 1e-6, `waist ${axis}: ${waist[k]}`);
  }
}

test('the page shows the simulated robot: every joint as the simulator has it', async () => {
  await sleep(1000);
  const seen = await shown();
  assertShowsTheSimulatedRobot(seen, await truthAt(seen.frame.time));
  assert.deepEqual(page.viewerErrors, []);
});

test('the waist follows a 0.2 m walk', async () => {
  const start = (await shown()).waist;
  await coshell(naming.address, 'pg.parsecmd :stepseq 0 -0.095 0 0.1 0.19 0 0.1 -0.19 0');
  let walked = false;
  for (let tries = 0; tries < 200; tries++) {
    await sleep(100);
    const walking = (await coshell(naming.address, 'get pg.inprocess')).includes('(1)');
    if (walking) walked = true;
    else if (walked) break;
  }
  assert.ok(walked, 'pg never walked');
  const end = await shown();
  assertShowsTheSimulatedRobot(end, await truthAt(end.frame.time));
  assert.ok(end.waist[0] - start[0] > 0.15, `the waist moved ${end.waist[0] - start[0]} m forward`);
});

test('the screenshot shows the robot', async () => {
  const withRobot = await screenshotImage(page);
  await page.evaluate(() => window.sotViewer.setRobotVisible(false));
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const without = await screenshotImage(page);
  await page.evaluate(() => window.sotViewer.setRobotVisible(true));
  // Pixels of the 3-D view (left of the side panel) that differ with and without the robot.
  let differing = 0, total = 0;
  for (let y = 0; y < withRobot.height; y++) {
    for (let x = 0; x < withRobot.width - 400; x++) {
      const i = 4 * (y * withRobot.width + x);
      const d = Math.abs(withRobot.data[i] - without.data[i]) + Math.abs(withRobot.data[i + 1] - without.data[i + 1])
        + Math.abs(withRobot.data[i + 2] - without.data[i + 2]);
      if (d > 30) differing++;
      total++;
    }
  }
  assert.ok(differing / total > 0.03, `only ${differing} of ${total} pixels are the robot's`);
});

test('a page opened in the middle of the run gets the scene at once', async () => {
  const late = await openViewer(browser, viewer.url, { timeout: 10000 });
  const seen = await shown(late);
  assertShowsTheSimulatedRobot(seen, await truthAt(seen.frame.time));
  const first = await page.evaluate(() => window.sotViewer.frame().time);
  assert.ok(Math.abs(seen.frame.time - first) < 0.5);
  await late.close();
});

test('an unknown signal gets a clear message; a command is never sent', async () => {
  // The viewer holds the observer's coshell, which refuses any change.
  const { coshell: held } = await page.evaluate(() => window.sotViewer.status());
  assert.ok(held.connected && held.message.startsWith('sot/coshell-observer '), held.message);
  const stackBefore = await coshell(naming.address, 'sot.display');
  const framesBefore = await page.evaluate(() => window.sotViewer.framesReceived);
  for (const typed of ['dyn.nothing', 'sot.push taskLegs', 'OpenHRP.forceRARM']) {
    await page.fill('#watch-input', typed);
    await page.press('#watch-input', 'Enter');
  }
  let state;
  for (let tries = 0; tries < 50; tries++) {
    await sleep(100);
    state = await page.evaluate(() => ({ errors: window.sotViewer.errors, watched: window.sotViewer.watched() }));
    if (state.watched.includes('OpenHRP.forceRARM') && state.errors.length >= 2) break;
  }
  assert.ok(state.errors.some((e) => e.includes("cannot watch dyn.nothing: unknown signal 'nothing'")), state.errors.join('\n'));
  assert.ok(state.errors.some((e) => e.includes("'sot.push taskLegs' is not a signal name")), state.errors.join('\n'));
  assert.ok(state.watched.includes('OpenHRP.forceRARM'));
  assert.ok(!state.watched.includes('dyn.nothing'));
  assert.equal(await coshell(naming.address, 'sot.display'), stackBefore);
  const shownError = await page.textContent('#watch-error');
  assert.match(shownError, /not a signal name|unknown signal/);
  await sleep(500);
  assert.ok(await page.evaluate(() => window.sotViewer.framesReceived) > framesBefore + 10, 'frames stopped');
});

test('the simulator killed: the page says so; started again: it reconnects', async () => {
  await simulator.stop('SIGKILL');
  let status;
  for (let tries = 0; tries < 50; tries++) {
    await sleep(100);
    status = await page.evaluate(() => window.sotViewer.status());
    if (status.simulator && !status.simulator.connected) break;
  }
  assert.equal(status.simulator.connected, false, JSON.stringify(status));
  assert.ok(await page.isVisible('#simulator-banner'));
  assert.match(await page.textContent('#simulator-banner'), /simulator lost/);

  simulator = await startSimulator(naming.address, dir, { name: 'simulator-again' });
  let seen;
  for (let tries = 0; tries < 100; tries++) {
    await sleep(100);
    status = await page.evaluate(() => window.sotViewer.status());
    seen = await shown();
    if (status.simulator.connected && seen.frame.time < 5) break;
  }
  assert.equal(status.simulator.connected, true);
  assert.ok(!(await page.isVisible('#simulator-banner')));
  assertShowsTheSimulatedRobot(seen, await truthAt(seen.frame.time));
});
