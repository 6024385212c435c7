// The side panel and the banners over the view.

const SEEK_INTERVAL_MS = 100; // at most this often while the timeline is dragged

const $ = (id) => document.getElementById(id);

function setState(element, ok, text) {
  element.textContent = text;
  element.classList.toggle('ok', ok);
  element.classList.toggle('bad', !ok);
}

// Keeps the drawing of an untrusted SVG: no scripts, handlers or javascript: links.
function sanitizedSvg(text) {
  const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
  const svg = doc.documentElement;
  if (svg.nodeName.toLowerCase() !== 'svg' || doc.querySelector('parsererror')) return null;
  svg.querySelectorAll('script, foreignObject').forEach((e) => e.remove());
  for (const element of [svg, ...svg.querySelectorAll('*')]) {
    for (const attr of [...element.attributes]) {
      if (/^on/i.test(attr.name) || /^\s*javascript:/i.test(attr.value)) element.removeAttribute(attr.name);
    }
  }
  return document.importNode(svg, true);
}

export class Panel {
  // send(object) sends a message to the server.
  constructor(send) {
    this.send = send;
    this.replay = null;
    this.duration = null;
    this.dragging = false;
    this.lastSeek = 0;
    this.pendingSeek = null;

    $('play').addEventListener('click', () => {
      this.send({ type: this.replay?.playing ? 'pause' : 'play' });
    });
    $('speed').addEventListener('change', (e) => {
      this.send({ type: 'speed', value: Number(e.target.value) });
    });

    const timeline = $('timeline');
    timeline.addEventListener('pointerdown', () => { this.dragging = true; });
    for (const type of ['pointerup', 'pointercancel']) {
      timeline.addEventListener(type, () => { this.dragging = false; });
    }
    timeline.addEventListener('input', () => this.seek(Number(timeline.value), false));
    timeline.addEventListener('change', () => {
      this.dragging = false;
      this.seek(Number(timeline.value), true);
    });

    $('watch-form').addEventListener('submit', (e) => {
      e.preventDefault();
      const input = $('watch-input');
      const signal = input.value.trim();
      if (!signal) return;
      $('watch-error').hidden = true;
      this.send({ type: 'watch', signal });
      input.value = '';
    });
  }

  // Seeks while dragging are thinned out; the last one is always sent.
  seek(time, final) {
    clearTimeout(this.pendingSeek);
    const wait = this.lastSeek + SEEK_INTERVAL_MS - performance.now();
    if (final || wait <= 0) {
      this.lastSeek = performance.now();
      this.send({ type: 'seek', time });
    } else {
      this.pendingSeek = setTimeout(() => this.seek(time, true), wait);
    }
    this.showReplayTime(time);
  }

  setMode(mode, duration) {
    const badge = $('mode');
    badge.textContent = mode ?? '—';
    badge.className = `badge ${mode ?? ''}`;
    $('replay').hidden = mode !== 'replay';
    if (mode === 'replay' && Number.isFinite(duration)) this.setDuration(duration);
  }

  setDuration(duration) {
    this.duration = duration;
    $('timeline').max = String(duration);
  }

  setReplay(replay) {
    this.replay = replay;
    if (Number.isFinite(replay.duration)) this.setDuration(replay.duration);
    $('play').textContent = replay.playing ? 'Pause' : 'Play';
    $('speed').value = String(replay.speed);
    this.setReplayTime(replay.time);
  }

  // The time of the replay as played, unless the user holds the slider.
  setReplayTime(time) {
    if (this.dragging || !Number.isFinite(time)) return;
    $('timeline').value = String(time);
    this.showReplayTime(time);
  }

  showReplayTime(time) {
    const total = Number.isFinite(this.duration) ? this.duration.toFixed(2) : '?';
    $('replay-time').textContent = `${time.toFixed(2)} / ${total} s`;
  }

  setReadouts({ time, rtf, fps }) {
    $('time').textContent = Number.isFinite(time) ? `${time.toFixed(3)} s` : '—';
    $('rtf').textContent = Number.isFinite(rtf) ? `${rtf.toFixed(2)}×` : '—';
    $('fps').textContent = `${fps} fps`;
  }

  setServer(open) {
    setState($('server-state'), open, open ? 'connected' : 'lost — reconnecting');
    $('server-banner').hidden = open;
  }

  setStatus(status) {
    const sim = status.simulator ?? { connected: false, message: '' };
    const coshell = status.coshell ?? { connected: false, message: '' };
    const describe = (s) => (s.connected ? 'connected' : 'lost') + (s.message ? `: ${s.message}` : '');
    setState($('simulator-state'), sim.connected, describe(sim));
    setState($('coshell-state'), coshell.connected, describe(coshell));
    $('decision').textContent = status.decision ?? '—';

    const banner = $('simulator-banner');
    banner.hidden = sim.connected;
    banner.textContent = `simulator lost${sim.message ? `: ${sim.message}` : ''} — reconnecting`;
  }

  setModelError(message) {
    const banner = $('model-banner');
    banner.textContent = `robot model not loaded: ${message}`;
    banner.hidden = false;
  }

  setStack(text) {
    $('stack').textContent = text;
  }

  setGraph(text) {
    const svg = sanitizedSvg(text);
    if (svg) $('graph').replaceChildren(svg);
    else $('graph').textContent = 'the entity graph received is not a readable SVG';
  }

  showError(message) {
    const box = $('watch-error');
    box.textContent = message;
    box.hidden = false;
  }
}
