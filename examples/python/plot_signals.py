#!/usr/bin/python3
"""Records dyn.com and the wrist forces through watch() and saves a figure.

    PYTHONPATH=build/python examples/python/plot_signals.py --naming 127.0.0.1:2809 \\
        --seconds 10 --output out/python-signals.png
"""
import argparse
import threading

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import sot  # noqa: E402

SIGNALS = {"dyn.com": "CoM (m)", "OpenHRP.forceRARM": "right wrist force (N)", "OpenHRP.forceLARM": "left wrist force (N)"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--naming", default=sot.DEFAULT_NAMING, help="the naming service, HOST:PORT")
    parser.add_argument("--seconds", type=float, default=10.0, help="how long to record (wall time)")
    parser.add_argument("--every", type=float, default=0.05, help="seconds between two samples")
    parser.add_argument("--output", default="out/python-signals.png", help="the figure (PNG)")
    args = parser.parse_args()
    count = max(1, int(round(args.seconds / args.every)))

    # One client per thread (a client serves one call at a time); the three watch side by side.
    records = {}

    def record(signal):
        shell = sot.Coshell(args.naming, reconnect_timeout=10)
        records[signal] = list(shell.watch(signal, every=args.every, count=count))

    threads = [threading.Thread(target=record, args=(s,)) for s in SIGNALS]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    missing = [s for s in SIGNALS if s not in records]
    if missing:
        raise SystemExit(f"plot_signals.py: could not record {', '.join(missing)}")

    figure, axes = plt.subplots(len(SIGNALS), 1, sharex=True, figsize=(8, 7))
    for axis, (signal, label) in zip(axes, SIGNALS.items()):
        times = np.array([t for t, _ in records[signal]])
        values = np.array([v[:3] for _, v in records[signal]])
        for column, name in enumerate("xyz"):
            axis.plot(times, values[:, column], label=f"{name}")
        axis.set_ylabel(label)
        axis.legend(loc="upper right")
    axes[-1].set_xlabel("time since the first sample (s)")
    figure.suptitle("recorded through sot.Coshell.watch (readVector)")
    figure.savefig(args.output, dpi=90)
    print(f"plot_signals.py: {count} samples of {', '.join(SIGNALS)} in {args.output}")


if __name__ == "__main__":
    main()
