import time

import numpy as np
import pytest

from conftest import MASTER_SEQUENCES
from a2sn.batches import BatchRunner
from a2sn.decision import NONE, decide_trace
from a2sn.engine import Pool
from a2sn.sequences import generate_sequences, load_master_sequences
from a2sn.settings import THESIS_ALPHA, THESIS_BETA
from a2sn.simulation import evaluate_streams, generate_stream, run_sequence, simulate_realtime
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
