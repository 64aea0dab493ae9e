"""Execution modes of the recogniser (thesis §13.2.3-13.2.4), all without ROS.

- ``run_sequence`` / ``run_sequences``: discrete event simulation, a fixed tick ``dt`` and
  no sleeping, for evaluating many sequences fast.
- ``PeriodicWorker`` / ``simulate_realtime``: the threaded real-time mode, an input thread
  feeding events as they happen and a pool thread updating at a fixed rate (the same
  worker runs the pool and the plotter of the ROS node).
- ``BatchRunner`` / ``generate_stream`` / ``evaluate_streams``: consecutive actions and changes
  mid-action: a new batch of graphs started at a constant rate, batches retired by utility.
"""
import threading
import time

import numpy as np

from .decision import NONE, decide_trace
from .sequences import Sequence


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


class PeriodicWorker:
    """A thread calling ``work()`` at a fixed rate until ``stop()`` or ``is_shutdown()``.

    It sleeps on a threading.Condition, so ``stop()`` wakes it at once; ticks keep to the
    rate's schedule (a late tick is not made up for by bunching the following ones).
    ``is_shutdown`` and ``clock`` are injected (rospy.is_shutdown and rospy.get_time in the
    node, so that ticks follow simulated time), keeping this module ROS-free. It waits at
    most ``max_wait_s`` of real time between looks at the clock (default: one period), so a
    simulated clock running faster than real time (``rosbag play -r 4``) needs a smaller one.
    """

    def __init__(self, rate_hz, work, is_shutdown=lambda: False, clock=time.monotonic, name="a2sn-worker",
                 max_wait_s=None):
        if not rate_hz > 0:
            raise ValueError("rate must be > 0")
        self.period = 1.0 / rate_hz
        self.max_wait_s = self.period if max_wait_s is None else max_wait_s
        self._work = work
        self._is_shutdown = is_shutdown
        self._clock = clock
        self._stopped = False
        self._condition = threading.Condition()
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)

    def start(self):
        self._thread.start()
        return self

    def stop(self, timeout=None):
        with self._condition:
            self._stopped = True
            self._condition.notify_all()
        if self._thread.is_alive() and threading.current_thread() is not self._thread:
            self._thread.join(timeout)

    def join(self, timeout=None):
        self._thread.join(timeout)

    @property
    def alive(self):
        return self._thread.is_alive()

    def _run(self):
        next_time = self._clock() + self.period
        while True:
            with self._condition:
                while not self._stopped:
                    remaining = next_time - self._clock()
                    if remaining <= 0:
                        break
                    if remaining > 2 * self.period:  # the clock went back (a bag restarted)
                        next_time = self._clock() + self.period
                    # Wake at least every max_wait_s: a simulated clock may run at any speed.
                    self._condition.wait(min(remaining, self.max_wait_s))
                if self._stopped or self._is_shutdown():
                    return
            self._work()
            next_time = max(next_time + self.period, self._clock())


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


class BatchRunner:
    """A pool running batches of its graphs started every ``period_s`` (§13.2.3).

    A batch is one activation wave: all graphs with their start node at 1 at the batch's
    start time. Its *utility* is its best maxNodeVal divided by its age in seconds; a batch
    is retired once older than ``period_s`` with utility below ``min_utility`` (its wave has
    passed), or older than ``max_age_s``. The runner's decision is the youngest batch's that
    recognises an action, so a new action shows as soon as a fresh wave recognises it.
    After a tick, ``values`` (batches, graphs), ``ages`` (batches,) and ``reported`` (the
    deciding batch, else the one with the highest value) describe the pool.
    """

    def __init__(self, pool, dt, alpha, beta, period_s, max_age_s, min_utility):
        self.pool, self.dt = pool, dt
        self.alpha, self.beta = alpha, beta
        self.period_s, self.max_age_s, self.min_utility = period_s, max_age_s, min_utility
        self.reset()

    def reset(self):
        self.pool.reset(n_batches=1)
        self.time = 0.0
        self.starts = [0.0]

    def tick(self, events):
        """Advance one tick with ``events`` active; returns the decided graph index or NONE."""
        if self.time - self.starts[-1] >= self.period_s - 1e-9:
            self.pool.add_batch()
            self.starts.append(self.time)
        self.pool.update_events(events)
        self.pool.update()
        self.time += self.dt
        values = self.pool.max_values().T  # (batches, graphs)
        ages = self.time - np.array(self.starts)
        utility = values.max(axis=1) / ages
        retire = [i for i in range(len(ages) - 1)  # the youngest batch always stays
                  if ages[i] > self.max_age_s or (ages[i] > self.period_s and utility[i] < self.min_utility)]
        decisions = decide_trace(values, self.alpha, self.beta)
        recognising = np.flatnonzero(decisions != NONE)
        self.reported = int(recognising[-1]) if len(recognising) else int(values.max(axis=1).argmax())
        self.values, self.ages = values, ages
        if retire:
            self.pool.remove_batches(retire)
            self.starts = [s for i, s in enumerate(self.starts) if i not in retire]
        return int(decisions[recognising[-1]]) if len(recognising) else NONE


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
