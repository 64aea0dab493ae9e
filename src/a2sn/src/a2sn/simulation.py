"""Offline execution modes of the recogniser (thesis §13.2.3-13.2.4), all without ROS.

- ``run_sequence`` / ``run_sequences``: discrete event simulation, a fixed tick ``dt`` and
  no sleeping, for evaluating many sequences fast.
- ``simulate_realtime``: the threaded real-time mode, an input thread feeding events as
  they happen and a worker.PeriodicWorker (the node's pool thread) updating at a fixed rate.
- ``generate_stream`` / ``evaluate_streams``: consecutive actions and changes mid-action,
  run through a batches.BatchRunner.
"""
import threading
import time

import numpy as np

from .sequences import Sequence
from .worker import PeriodicWorker


def run_sequence(pool, sequence, dt):
    """Max node values of every graph after each tick of ``sequence``: (ticks, graphs)."""
    pool.reset()
    ticks = sequence.active_per_tick(dt)
    trace = np.empty((len(ticks), len(pool.actions)))
    for k, events in enumerate(ticks):
        pool.update_events(events)
        pool.update()
        trace[k] = pool.max_values()[:, 0]
    return trace


def run_sequences(pool, sequences, dt, progress=None):
    """Traces of many sequences; ``progress`` wraps the iterable (e.g. a tqdm factory)."""
    iterable = progress(sequences) if progress else sequences
    return [run_sequence(pool, seq, dt) for seq in iterable]


def simulate_realtime(pool, sequence, rate_hz, speed=1.0):
    """Play one sequence in real time (``speed`` x faster) through a threaded pool.

    An input thread sets the active events at their interval boundaries (replacing the ROS
    input); a PeriodicWorker updates the pool at ``rate_hz`` (scaled by ``speed``) and
    records the max values. Returns the (ticks, graphs) trace, like run_sequence.
    """
    pool.reset()
    trace = []
    t0 = time.monotonic()

    def tick():
        pool.update()
        trace.append(pool.max_values()[:, 0])

    def feed():
        boundaries = sorted({b for iv in sequence.intervals for b in (iv.start, iv.end)})
        for b in boundaries:
            delay = t0 + b / speed - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            pool.update_events(iv.event for iv in sequence.intervals if iv.start <= b < iv.end)

    worker = PeriodicWorker(rate_hz * speed, tick, name="a2sn-pool")
    feeder = threading.Thread(target=feed, name="a2sn-input", daemon=True)
    worker.start()
    feeder.start()
    feeder.join()
    worker.stop()
    return np.array(trace).reshape(-1, len(pool.actions))


def generate_stream(generators, n_actions, rng, switch=False, hold_present=True):
    """A stream of ``n_actions`` consecutive actions (each different from the previous one).

    With ``switch``, every action but the last is abandoned at a random 30-70 % of its
    runtime (a change mid-action). Returns the concatenated Sequence and its segments
    ``[(action, start_s, end_s)]``.
    """
    actions = list(generators)
    intervals, segments, t = [], [], 0.0
    previous = None
    for i in range(n_actions):
        action = actions[rng.choice([j for j in range(len(actions)) if actions[j] != previous])]
        seq = generators[action].generate(rng, hold_present=hold_present)
        cut = seq.duration
        if switch and i < n_actions - 1:
            cut = seq.duration * rng.uniform(0.3, 0.7)
        for iv in seq.intervals:
            if iv.start < cut:
                intervals.append((iv.event, t + iv.start, t + min(iv.end, cut)))
        segments.append((action, t, t + cut))
        t += cut
        previous = action
    return Sequence("stream", "stream", intervals), segments


def evaluate_streams(runner, streams, actions):
    """Fraction of segments recognised (the runner decides the segment's action at some
    tick inside it) and the delay from a segment's start to that first decision, for the
    segments after the first (the delay after a switch), in seconds and as a fraction."""
    recognised, delays, fractions = [], [], []
    for seq, segments in streams:
        runner.reset()
        decisions = np.array([runner.tick(events) for events in seq.active_per_tick(runner.dt)])
        times = (np.arange(len(decisions)) + 1) * runner.dt
        for k, (action, start, end) in enumerate(segments):
            inside = (times > start) & (times <= end + 1e-9)
            hits = np.flatnonzero(inside & (decisions == actions.index(action)))
            recognised.append(len(hits) > 0)
            if k > 0 and len(hits):
                delays.append(times[hits[0]] - start)
                fractions.append((times[hits[0]] - start) / (end - start))
    return {
        "n_segments": len(recognised),
        "segments_recognised": float(np.mean(recognised)),
        "mean_delay_after_switch_s": float(np.mean(delays)) if delays else None,
        "mean_delay_after_switch_fraction": float(np.mean(fractions)) if fractions else None,
    }
