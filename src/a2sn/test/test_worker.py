"""The node's worker thread: its rate, its stop, a simulated clock and the injected shutdown check."""
import time

import numpy as np

from a2sn.worker import PeriodicWorker


def wait_for(condition, timeout_s=10.0):
    deadline = time.monotonic() + timeout_s
    while not condition() and time.monotonic() < deadline:
        time.sleep(0.005)
    return condition()


def on_schedule(ticks, t0, period, n):
    """The first ``n`` ticks after ``t0``: none before its slot t0 + k period (a loaded
    machine delays ticks, the schedule never moves forward), and not far behind it."""
    slots = t0 + period * np.arange(1, n + 1)
    late = np.asarray(ticks[:n]) - slots
    return len(ticks) >= n and late.min() >= -1e-3 * period and late[-1] < 3 * n * period


def test_periodic_worker_ticks_at_its_rate_and_stops_at_once():
    ticks = []
    t0 = time.monotonic()
    worker = PeriodicWorker(100.0, lambda: ticks.append(time.monotonic())).start()
    assert wait_for(lambda: len(ticks) >= 10)
    stop = time.monotonic()
    worker.stop()
    assert time.monotonic() - stop < 0.5
    assert on_schedule(ticks, t0, 0.01, 10)


def test_periodic_worker_keeps_its_rate_on_a_clock_ten_times_faster_than_real_time():
    """rosbag play -r 10: 1 Hz of simulated time is 10 ticks per real second."""
    start = time.monotonic()
    ticks = []
    fast = lambda: 10.0 * (time.monotonic() - start)  # noqa: E731
    t0 = fast()
    worker = PeriodicWorker(1.0, lambda: ticks.append(fast()), clock=fast, max_wait_s=0.01).start()
    assert wait_for(lambda: len(ticks) >= 8)  # 0.8 s of real time, not 8
    worker.stop()
    assert on_schedule(ticks, t0, 1.0, 8)


def test_periodic_worker_honours_the_injected_shutdown_check():
    calls = []
    worker = PeriodicWorker(200.0, lambda: calls.append(1), is_shutdown=lambda: len(calls) >= 3).start()
    worker.join(2.0)
    assert not worker.alive and len(calls) == 3
