"""Per-call time of the coshell's runAndRead and readVector from where this runs (one host of
bench_multihost), through the Python client: prints the medians and p99s in microseconds."""

import sys
import time

import sot


def per_call(call, count=2000):
    samples = []
    for _ in range(count):
        start = time.perf_counter()
        call()
        samples.append(time.perf_counter() - start)
    samples.sort()
    return samples[len(samples) // 2] * 1e6, samples[len(samples) * 99 // 100] * 1e6


shell = sot.Coshell(sys.argv[1], reconnect_timeout=30)
shell.run_and_read("engine.time")
shell.read_vector("dyn.com")
run = per_call(lambda: shell.run_and_read("get dyn.com"))
read = per_call(lambda: shell.read_vector("dyn.com"))
print(f"{run[0]:.1f} {run[1]:.1f} {read[0]:.1f} {read[1]:.1f}")
