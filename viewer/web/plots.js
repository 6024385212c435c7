// One uPlot per watched signal, one line per component, over the last 10 s.
import uPlot from 'uplot';

const WINDOW_S = 10;
// A jump in time larger than this (a seek, a restart) starts the plot afresh.
const MAX_STEP_S = 1;
const HEIGHT = 150;
const PALETTE = ['#1c7ed6', '#e03131', '#2f9e44', '#f08c00', '#ae3ec9', '#0c8599',
  '#e64980', '#5c940d', '#845ef7', '#495057'];

class SignalPlot {
  constructor(name, parent, onRemove) {
    this.name = name;
    this.root = document.createElement('div');
    this.root.className = 'plot';
    this.root.dataset.signal = name;
    const header = document.createElement('div');
    header.className = 'plot-header';
    const title = document.createElement('span');
    title.textContent = name;
    const remove = document.createElement('button');
    remove.type = 'button';
    remove.className = 'remove';
    remove.title = `stop plotting ${name}`;
    remove.textContent = '×';
    remove.addEventListener('click', () => onRemove(name));
    header.append(title, remove);
    this.body = document.createElement('div');
    this.body.className = 'plot-body';
    this.root.append(header, this.body);
    parent.append(this.root);

    this.chart = null;
    this.components = null;
    this.reset(0);
  }

  // Forgets the history and, for a new component count, the chart.
  reset(components) {
    if (components !== this.components) {
      this.chart?.destroy();
      this.chart = null;
      this.body.textContent = components === 0 ? 'no value read yet' : '';
    }
    this.components = components;
    this.times = [];
    this.columns = Array.from({ length: components }, () => []);
    this.dirty = true;
  }

  push(time, values) {
    const last = this.times[this.times.length - 1];
    if (values.length > 0 && values.length !== this.components) this.reset(values.length);
    else if (last !== undefined && !(time >= last && time - last <= MAX_STEP_S)) this.reset(this.components);
    if (this.components === 0) return;

    this.times.push(time);
    // n = 0 (unreadable this time) leaves a gap.
    this.columns.forEach((column, k) => column.push(values.length ? values[k] : null));

    let old = 0;
    while (old < this.times.length && this.times[old] < time - WINDOW_S) old++;
    if (old > 0) {
      this.times.splice(0, old);
      for (const column of this.columns) column.splice(0, old);
    }
    this.dirty = true;
  }

  draw() {
    if (!this.dirty) return;
    this.dirty = false;
    if (this.components === 0) return;
    const data = [this.times, ...this.columns];
    if (!this.chart) {
      this.chart = new uPlot(this.options(), data, this.body);
    } else {
      this.chart.setData(data);
    }
  }

  options() {
    const series = [{ label: 't (s)' }];
    for (let k = 0; k < this.components; k++) {
      series.push({ label: `[${k}]`, stroke: PALETTE[k % PALETTE.length], width: 1.5 });
    }
    return {
      width: this.width(),
      height: HEIGHT,
      series,
      scales: {
        x: { time: false, range: (_u, _min, max) => (max == null ? [0, WINDOW_S] : [max - WINDOW_S, max]) },
      },
      axes: [{ size: 28 }, { size: 52 }],
      cursor: { drag: { x: false, y: false } },
      legend: { live: true },
    };
  }

  width() {
    return Math.max(120, this.body.clientWidth);
  }

  resize() {
    this.chart?.setSize({ width: this.width(), height: HEIGHT });
  }

  destroy() {
    this.chart?.destroy();
    this.root.remove();
  }
}

export class Plots {
  constructor(container, onRemove) {
    this.container = container;
    this.onRemove = onRemove;
    this.plots = new Map();
    new ResizeObserver(() => this.plots.forEach((p) => p.resize())).observe(container);
  }

  // The server's watched set is the set of plots; histories of kept signals stay.
  setSignals(names) {
    for (const [name, plot] of this.plots) {
      if (!names.includes(name)) {
        plot.destroy();
        this.plots.delete(name);
      }
    }
    for (const name of names) {
      if (!this.plots.has(name)) this.plots.set(name, new SignalPlot(name, this.container, this.onRemove));
    }
  }

  push(time, signals) {
    for (const [name, plot] of this.plots) {
      const values = signals.get(name);
      if (values) plot.push(time, values);
    }
  }

  draw() {
    this.plots.forEach((p) => p.draw());
  }

  names() {
    return [...this.plots.keys()];
  }
}
