#!/usr/bin/python3
"""The Python client beside the C++ client it wraps, same run, against sot-server (an engine
ticking every 5 ms, no robot) and omniNames of its own:

* read_vector of 36 doubles: Python's call, and the C++ client's (the same CoshellClient, looped
  in C++), in alternating blocks; the medians of the blocks. Goal (quoted): within 10 us.
* robot.f.errorIN = v (one `set` line each) per second, beside runAndRead of the same line from
  C++. Goal (quoted): 10 000 per second or more.

    build/bench/bench_python [BLOCKS]     (default 20 blocks of 200 calls)
"""
import os
import signal
import statistics
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(os.environ["SOT_BINARY_DIR"], "python"),
                os.path.join(os.environ["SOT_SOURCE_DIR"], "tests", "python")]

import numpy as np  # noqa: E402

import sot  # noqa: E402
from conftest import Process, binary, free_port, listening  # noqa: E402

CALLS = 200


def main():
    blocks = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    with tempfile.TemporaryDirectory(prefix="sot-bench-python-") as directory:
        port = free_port()
        names = Process(["/usr/bin/omniNames", "-start", str(port), "-always", "-datadir", directory,
                         "-ORBendPoint", f"giop:tcp:127.0.0.1:{port}"], directory, "omniNames")
        while not listening(port):
            time.sleep(0.05)
        naming = f"127.0.0.1:{port}"
        server = Process([binary("bin/sot-server"), "--naming", naming], directory, "server")
        try:
            run(naming, blocks)
        finally:
            server.stop(signal.SIGTERM)
            names.stop(signal.SIGKILL)


def run(naming, blocks):
    shell = sot.Coshell(naming, reconnect_timeout=10)
    rank = shell.create_output_vector_signal("bench")
    shell.write_output_vector_signal(rank, np.arange(36.0))
    assert shell.read_vector("coshell.bench").shape == (36,)
    robot = sot.connect(naming)
    robot.load_plugin("sot-core")
    feature = robot.new("FeatureGeneric", "f")
    value = np.array([0.1, 0.2, 0.3])
    line = "set f.errorIN [3](0.1,0.2,0.3)"

    python_read, cpp_read, python_set, cpp_set = [], [], [], []
    for _ in range(blocks):
        start = time.perf_counter()
        for _ in range(CALLS):
            shell.read_vector("coshell.bench")
        python_read.append((time.perf_counter() - start) / CALLS)
        cpp_read.append(shell._time_calls("read_vector", "coshell.bench", CALLS) / CALLS)
        start = time.perf_counter()
        for _ in range(CALLS):
            feature.errorIN = value
        python_set.append((time.perf_counter() - start) / CALLS)
        cpp_set.append(shell._time_calls("run_and_read", line, CALLS) / CALLS)

    us = 1e6
    py_r, cpp_r = statistics.median(python_read) * us, statistics.median(cpp_read) * us
    py_s, cpp_s = statistics.median(python_set), statistics.median(cpp_set)
    print(f"{blocks} blocks of {CALLS} calls, medians of the blocks, same run")
    print(f"read_vector (36 doubles)   Python {py_r:7.1f} us   C++ client {cpp_r:7.1f} us   "
          f"difference {py_r - cpp_r:+6.1f} us   (goal, quoted: within 10 us)")
    print(f"robot.f.errorIN = v        Python {1 / py_s:7.0f} /s   C++ runAndRead {1 / cpp_s:7.0f} /s   "
          f"ratio {cpp_s / py_s:4.2f}   (goal, quoted: 10000 /s or more)")


if __name__ == "__main__":
    main()
