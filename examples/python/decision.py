#!/usr/bin/python3
"""The case study's decision logic in Python, as sot-decision does it: ask the planner for the
steps to the person, send them to pg, poll pg.inprocess each second of robot time until the walk
is over, then run the interaction script.

    PYTHONPATH=build/python examples/python/decision.py --naming 127.0.0.1:2809 \\
        --person 1.2,0,180 --distance 0.5 --interaction-script scripts/interact.sot
"""
import argparse
import math
import sys
import time

import sot


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--naming", default=sot.DEFAULT_NAMING, help="the naming service, HOST:PORT")
    parser.add_argument("--person", required=True, help="x,y,yaw: where the person stands (m, m, degrees)")
    parser.add_argument("--distance", type=float, default=0.5, help="how far in front of the person to stop (m)")
    parser.add_argument("--interaction-script", required=True, help="the script to run once the walk is over")
    parser.add_argument("--poll", type=float, default=1.0, help="robot seconds between two readings of pg.inprocess")
    parser.add_argument("--walk-timeout", type=float, default=60.0, help="robot seconds the walk may take")
    args = parser.parse_args()
    x, y, yaw = (float(v) for v in args.person.split(","))
    script = open(args.interaction_script).read()

    shell = sot.Coshell(args.naming, reconnect_timeout=10)
    dt = float(shell.run_and_read("engine.dt"))

    def robot_time():
        return int(shell.run_and_read("engine.time")) * dt

    def say(transition):
        print(f"t = {robot_time():.3f} s  {transition}", flush=True)

    q = shell.read_vector("pg.position")
    start = (q[0], q[1], q[5])
    plan = sot.Planner(args.naming).plan_to_person(start, (x, y, math.radians(yaw)), args.distance)
    say(f"STARTING -> PLANNING (the robot at {start[0]:.3f}, {start[1]:.3f})")
    if plan["steps"]:
        stepseq = " ".join(repr(float(v)) for step in plan["steps"] for v in step)
        shell.run_and_read("pg.parsecmd :stepseq " + stepseq)
        walk_start = robot_time()
        say(f"PLANNING -> WALKING ({len(plan['steps']) - 1} steps to {plan['goal'][0]:.3f}, {plan['goal'][1]:.3f})")
        next_poll = walk_start + args.poll
        while True:
            now = robot_time()
            if now >= next_poll - 1e-9:
                if shell.read_vector("pg.inprocess")[0] == 0:
                    break
                if now - walk_start > args.walk_timeout:
                    sys.exit(f"decision.py: pg.inprocess is still 1 after {now - walk_start:.1f} s of robot time")
                while next_poll <= now + 1e-9:
                    next_poll += args.poll
            time.sleep(0.01)
        say("WALKING -> SWITCHING")
    try:
        shell.run_and_read(script)
    except sot.CommandFailed as error:
        sys.exit(f"decision.py: the interaction script {args.interaction_script} failed: {error}")
    say("SWITCHING -> INTERACTING")


if __name__ == "__main__":
    main()
