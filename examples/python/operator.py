#!/usr/bin/python3
"""A remote operator's signal in the control law, as in the paper's telepresence experiment
(§IV-D): a hand offset written at 50 Hz through the coshell's vector-signal operations and plugged
into the force tasks' `offset`; the hands follow it on top of their compliance, standing or
walking (scripts/walk-with-person.sot). Only the offset's changes move the hands, so when this
client stops or is killed the last value stays and the hands stay where it put them.

    PYTHONPATH=build/python examples/python/operator.py --naming 127.0.0.1:2809 \\
        --axis z --amplitude 0.05 --period 2 --seconds 10
"""
import argparse
import math
import time

import sot


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--naming", default=sot.DEFAULT_NAMING, help="the naming service, HOST:PORT")
    parser.add_argument("--signal", default="handOffset", help="the coshell output to create: coshell.SIGNAL")
    parser.add_argument("--tasks", default="taskForce,taskForceLH", help="the force tasks whose offset it drives")
    parser.add_argument("--axis", choices="xyz", default="z", help="world axis of the sinusoid")
    parser.add_argument("--amplitude", type=float, default=0.05, help="of the sinusoid (m)")
    parser.add_argument("--period", type=float, default=2.0, help="of the sinusoid (s)")
    parser.add_argument("--rate", type=float, default=50.0, help="writes per second")
    parser.add_argument("--seconds", type=float, default=0.0, help="how long to write (0: until interrupted)")
    args = parser.parse_args()
    if args.rate <= 0 or args.period <= 0 or abs(args.amplitude) > 0.2:
        parser.error("--rate and --period must be positive, --amplitude at most 0.2 m")

    shell = sot.Coshell(args.naming, reconnect_timeout=10)
    rank = shell.create_output_vector_signal(args.signal)
    offset = [0.0, 0.0, 0.0]
    shell.write_output_vector_signal(rank, offset)
    for task in args.tasks.split(","):
        shell.run_and_read(f"plug coshell.{args.signal} {task}.offset")
    dt = float(shell.run_and_read("engine.dt"))
    start_tick = int(shell.run_and_read("engine.time"))
    start = time.monotonic()
    print(f"writing coshell.{args.signal} from robot time {start_tick * dt:.3f} s", flush=True)
    axis = "xyz".index(args.axis)
    writes = 0
    try:
        while args.seconds <= 0 or time.monotonic() - start < args.seconds:
            elapsed = time.monotonic() - start
            offset[axis] = args.amplitude * math.sin(2 * math.pi * elapsed / args.period)
            shell.write_output_vector_signal(rank, offset)
            writes += 1
            time.sleep(max(0.0, start + writes / args.rate - time.monotonic()))
    except KeyboardInterrupt:
        pass
    print(f"{writes} writes in {time.monotonic() - start:.2f} s; the last offset {offset} stays", flush=True)


if __name__ == "__main__":
    main()
