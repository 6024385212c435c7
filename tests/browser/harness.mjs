// Real processes for the browser tests: omniNames on a free loopback port, the simulator with the
// SoT controller, sot-viewer, coshell commands. Each process is stopped by its own pid.
import { execFile, spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { promisify } from 'node:util';

export const SOURCE = process.env.SOT_SOURCE_DIR;
export const BINARY = process.env.SOT_BINARY_DIR;
if (!SOURCE || !BINARY) throw new Error('SOT_SOURCE_DIR and SOT_BINARY_DIR must be set (ctest sets them)');

export const source = (p) => path.join(SOURCE, p);
export const binary = (p) => path.join(BINARY, p);
export const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

export function workdir(prefix) {
  return fs.mkdtempSync(path.join(os.tmpdir(), prefix));
}

function listening(port) {
  return new Promise((resolve) => {
    const socket = net.connect({ host: '127.0.0.1', port });
    socket.once('connect', () => { socket.destroy(); resolve(true); });
    socket.once('error', () => resolve(false));
  });
}

// A loopback port nobody listens on, below the kernel's ephemeral range (where the servers' own
// endpoints are bound).
export async function freePort() {
  let low = 32768;
  try {
    low = Number(fs.readFileSync('/proc/sys/net/ipv4/ip_local_port_range', 'utf8').split(/\s+/)[0]);
  } catch { /* the default */ }
  for (let i = 0; i < 100; i++) {
    const port = Math.max(1024, low - 12000) + Math.floor(Math.random() * 11000);
    if (!(await listening(port))) return port;
  }
  throw new Error('no free loopback port');
}

// A child process whose output goes to a file.
export class Process {
  constructor(args, dir, name) {
    this.logPath = path.join(dir, `${name}.log`);
    const log = fs.openSync(this.logPath, 'w');
    this.child = spawn(args[0], args.slice(1), { stdio: ['ignore', log, log] });
    fs.closeSync(log);
    this.exitCode = undefined;
    this.exited = new Promise((resolve) => {
      this.child.once('exit', (code, signal) => {
        this.exitCode = code ?? signal;
        resolve(this.exitCode);
      });
    });
  }

  get pid() { return this.child.pid; }
  running() { return this.exitCode === undefined; }
  output() { return fs.readFileSync(this.logPath, 'utf8'); }

  async stop(signal = 'SIGTERM', timeoutMs = 30000) {
    if (this.running()) {
      process.kill(this.pid, signal);
      const timer = setTimeout(() => { if (this.running()) process.kill(this.pid, 'SIGKILL'); }, timeoutMs);
      await this.exited;
      clearTimeout(timer);
    }
    return this.exitCode;
  }

  // Waits until the output matches `pattern`; returns the match.
  async waitFor(pattern, timeoutMs = 30000) {
    const deadline = Date.now() + timeoutMs;
    while (Date.now() < deadline) {
      const match = this.output().match(pattern);
      if (match) return match;
      if (!this.running()) throw new Error(`${this.logPath}: exited (${this.exitCode}) before ${pattern}:\n${this.output()}`);
      await sleep(50);
    }
    throw new Error(`${this.logPath}: no ${pattern} after ${timeoutMs} ms:\n${this.output()}`);
  }
}

export async function startNaming(dir) {
  const port = await freePort();
  const data = path.join(dir, 'naming');
  fs.mkdirSync(data);
  const names = new Process(['/usr/bin/omniNames', '-start', String(port), '-always', '-datadir', data,
    '-errlog', path.join(data, 'errors.log'), '-ORBendPoint', `giop:tcp:127.0.0.1:${port}`], dir, 'omniNames');
  const deadline = Date.now() + 10000;
  while (!(await listening(port))) {
    if (Date.now() > deadline || !names.running()) throw new Error(`omniNames did not start: ${names.output()}`);
    await sleep(50);
  }
  return { process: names, address: `127.0.0.1:${port}` };
}

const run = promisify(execFile);

// The coshell's answers to the commands, one after the other.
export async function coshell(naming, ...commands) {
  const args = ['--naming', naming, '--wait', '30'];
  for (const command of commands) args.push('-c', command);
  const { stdout } = await run(binary('bin/coshell'), args, { timeout: 60000 });
  return stdout;
}

// sot-simulator paced at wall time, the SoT controller in it, answering the coshell.
export async function startSimulator(naming, dir, {
  scene = 'simulator/scenes/case-study.scene', script = 'scripts/case-study.sot', duration = 600,
  name = 'simulator', timing = null, cpus = null,
} = {}) {
  const args = [...(cpus ? ['taskset', '-c', cpus] : []), binary('bin/sot-simulator'), '--realtime', '--naming', naming, '--scene', source(scene),
    '--duration', String(duration), '--log', path.join(dir, `${name}-trace.csv`),
    '--controller', binary('lib/sot-openhrp-controller.so'),
    '--controller-option', `script=${source(script)}`,
    '--controller-option', `naming=${naming}`];
  if (timing) args.push('--controller-option', `timing=${timing}`);
  const simulator = new Process(args, dir, name);
  await coshell(naming, 'engine.time');
  simulator.trace = path.join(dir, `${name}-trace.csv`);
  return simulator;
}

// sot-viewer on a free loopback port; resolves once it prints its URL.
export async function startViewer(dir, args, { name = 'viewer', cpus = null } = {}) {
  const viewer = new Process([...(cpus ? ['taskset', '-c', cpus] : []), binary('bin/sot-viewer'),
    '--listen', '127.0.0.1:0', ...args], dir, name);
  viewer.url = (await viewer.waitFor(/open (http:\/\/\S+)/))[1];
  return viewer;
}

// The simulator's --log: header and rows of numbers.
export function readTrace(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  const header = lines[0].split(',');
  // The last line may be half written while the simulator runs.
  const rows = lines.slice(1).map((line) => line.split(',').map(Number)).filter((row) => row.length === header.length);
  return { header, rows, column: (name) => header.indexOf(name) };
}

// The row of the trace at simulated time t (each row ends a 5 ms period).
export function rowAt(trace, t) {
  return trace.rows.find((row) => Math.abs(row[0] - t) < 1e-6);
}
