import time

import numpy as np
import pytest

from conftest import MASTER_SEQUENCES
from a2sn.decision import NONE, decide_trace
from a2sn.engine import Pool
from a2sn.evaluation import THESIS_ALPHA, THESIS_BETA
from a2sn.sequences import generate_sequences, load_master_sequences
from a2sn.simulation import (BatchRunner, PeriodicWorker, evaluate_streams, generate_stream, run_sequence,
                             simulate_realtime)
from a2sn.training import build_graphs


@pytest.fixture(scope="module")
def thesis_pool():
    objects, generators = load_master_sequences(MASTER_SEQUENCES)
    graphs = build_graphs(generate_sequences(generators, 5, np.random.default_rng(0)), objects)
    return Pool(graphs, decay=0.9), generators


def first_decision(trace):
    d = decide_trace(trace, THESIS_ALPHA, THESIS_BETA)
    return d[d != NONE][0] if (d != NONE).any() else NONE


def test_discrete_event_simulation_recognises_the_performed_action(thesis_pool):
    pool, generators = thesis_pool
    seq = generators["coffee"].generate(np.random.default_rng(5))
    trace = run_sequence(pool, seq, 1.0)
    assert trace.shape == (seq.n_ticks(1.0), 3)
    assert pool.actions[first_decision(trace)] == "coffee"


def test_real_time_simulation_agrees_with_discrete_event_simulation(thesis_pool):
    pool, generators = thesis_pool
    seq = generators["cereals"].generate(np.random.default_rng(6))
    des = run_sequence(pool, seq, 1.0)
    speed = 20.0  # 50 ms ticks: above the scheduling jitter of a loaded machine
    t0 = time.monotonic()
    live = simulate_realtime(pool, seq, rate_hz=1.0, speed=speed)
    assert time.monotonic() - t0 < seq.duration / speed + 2.0
    assert abs(len(live) - len(des)) <= 0.1 * len(des) + 1
    assert first_decision(live) == first_decision(des) == pool.actions.index("cereals")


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


def test_stream_segments_follow_each_other(thesis_pool):
    _, generators = thesis_pool
    seq, segments = generate_stream(generators, 3, np.random.default_rng(2), switch=True)
    assert len(segments) == 3
    assert all(a != b for (a, _, _), (b, _, _) in zip(segments, segments[1:]))
    assert all(end == pytest.approx(nxt) for (_, _, end), (_, nxt, _) in zip(segments, segments[1:]))
    assert seq.duration == pytest.approx(segments[-1][2])


def test_batches_recognise_consecutive_actions_better_than_one_wave(thesis_pool):
    pool, generators = thesis_pool
    rng = np.random.default_rng(3)
    streams = [generate_stream(generators, 2, rng) for _ in range(15)]
    batched = BatchRunner(pool, 1.0, THESIS_ALPHA, THESIS_BETA, period_s=10, max_age_s=200, min_utility=1e-3)
    single = BatchRunner(pool, 1.0, THESIS_ALPHA, THESIS_BETA, period_s=1e9, max_age_s=1e9, min_utility=0)
    with_batches = evaluate_streams(batched, streams, pool.actions)
    one_wave = evaluate_streams(single, streams, pool.actions)
    assert with_batches["segments_recognised"] >= 0.9
    assert with_batches["segments_recognised"] > one_wave["segments_recognised"]
    assert pool.n_batches < 200 / 10 + 2  # old batches are retired
