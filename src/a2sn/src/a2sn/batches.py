"""Consecutive actions and changes mid-action (thesis §13.2.3): a new batch of the pool's graphs
started at a constant rate, batches retired by utility. The node runs one; so do
``a2sn evaluate-streams`` (simulation.evaluate_streams) and the stream tests."""
import numpy as np

from .decision import NONE, decide_trace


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
