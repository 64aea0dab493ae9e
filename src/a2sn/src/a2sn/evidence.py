"""Evidence A2SN: graphs that pool every training sequence of an action (the default recogniser).

The thesis's graphs are made of exact states, so a performance that visits a state no
training sequence visited stops their activation: on real recordings they act as a
nearest-neighbour rule over a handful of recordings. Here an action's graph keeps the
activation-spreading form but pools the evidence of all its training sequences:

- nodes are the action's events (plus the start node); the edge source -> target carries
  how often, in the action's training sequences, an onset of ``target`` followed one of
  ``source`` (the order), and each node how often its event started at all (repeats count:
  a second onset is a second observation);
- a graph's activation sits on the node of the last onset; each new onset of event e moves
  it along the edge from there to e, adding the edge's weight to the graph's value:
  log(mu P(e | previous, action) + (1 - mu) P(e | action)) (Laplace smoothing ``s`` over the
  events of all graphs, an unseen event counted as one more). A missing event costs nothing,
  an event rare in the action costs much, an unusual order costs more the more the
  action's recordings agree on their order;
- the graphs' values are log-likelihoods, so their softmax is the posterior of each action
  given the onsets so far (uniform prior). An action is recognised while its posterior is at
  least the calibrated threshold (calibration.py).

Every number is chosen on the training sequences alone (evidence_training.fit): ``s`` and ``mu`` by the
forced-choice accuracy at 25/50/75 % and at the end and the early true positives on
validation folds held out of the training sequences (nested cross-validation: inner
leave-one-group-out, or stratified folds), the threshold for at most 5 % false positives on
the same held-out sequences. The objective is the mean forced-choice accuracy + TP - 0.25 EDT
(training.py's weight of the EDT). mu = 0 is naive Bayes over the onsets.

Onsets of a labelled sequence are its intervals' starts (a repeat is a new interval, even
one right after the last); the node, which sees only the events active in each tick, takes
an event active now and not in the tick before as an onset (``new_onsets``).
"""
import math
from collections import Counter

import numpy as np

from .confidence import LOG_ODDS, decisions_at
from .decision import NONE

START = 0  # the start node's "event": no event id is 0 (ids are object id x 10 + kind >= 11)

def new_onsets(previous_active, active):
    """Events of ``active`` that were not in ``previous_active``, by event id."""
    return sorted(set(active) - set(previous_active))


def onsets_per_tick(sequence, dt):
    """[(tick, event)] of the onsets of ``sequence``: each interval's start, in the tick it
    falls in, in the order they start (as baseline.NaiveBayes reads them)."""
    return [(int(math.floor(iv.start / dt)), iv.event) for iv in sequence.intervals]


class EvidenceGraph:
    """One action's pooled counts: onsets per event, and transitions source -> target."""

    def __init__(self, action, onsets, transitions, n_sequences, active_s=None):
        self.action = action
        self.onsets = Counter(onsets)  # event -> onsets in the action's training sequences
        self.active_s = Counter(active_s or {})  # event -> seconds active in them
        self.transitions = Counter(transitions)  # (source event or START, event) -> times it followed
        self.n_sequences = int(n_sequences)

    @classmethod
    def from_sequences(cls, action, sequences, dt):
        """From the training sequences of ``action``: their onsets in order, their active ticks."""
        onsets, transitions, active_s = Counter(), Counter(), Counter()
        for sequence in sequences:
            events = [e for _, e in onsets_per_tick(sequence, dt)]
            onsets.update(events)
            transitions.update(zip([START] + events[:-1], events))
            for active in sequence.active_per_tick(dt):
                active_s.update({e: dt for e in active})
        return cls(action, onsets, transitions, len(sequences), active_s)

    @property
    def events(self):
        return set(self.onsets)


class EvidenceModel:
    """The graphs of all actions with their weights for one smoothing ``s`` and order weight ``mu``."""

    def __init__(self, graphs, smoothing, order_weight, duration_weight=0.0, threshold=None, objects=None):
        if not graphs:
            raise ValueError("no graphs")
        self.graphs = sorted(graphs, key=lambda g: g.action)
        self.actions = [g.action for g in self.graphs]
        self.smoothing, self.order_weight, self.threshold = float(smoothing), float(order_weight), threshold
        self.duration_weight = float(duration_weight)
        self.objects = list(objects) if objects is not None else None
        self.vocabulary = sorted(set().union(*(g.events for g in self.graphs)))
        self._index = {e: i for i, e in enumerate(self.vocabulary)}
        self.weights = self._weights()
        self.per_second = self._per_second()

    def _per_second(self):
        """(graphs, events + unseen) value per second an event is active: duration_weight x
        log P(event | action) of the active seconds (smoothed as the onsets)."""
        seconds = np.zeros((len(self.graphs), len(self.vocabulary) + 1))
        for g, graph in enumerate(self.graphs):
            for e, c in graph.active_s.items():
                seconds[g, self._index[e]] = c
        s = self.smoothing
        p = (seconds + s) / (seconds.sum(axis=1, keepdims=True) + s * seconds.shape[1])
        return self.duration_weight * np.log(p)

    def active_gain(self, active, dt):
        """The value each graph gains from the events ``active`` during one tick of ``dt``."""
        return dt * self.per_second[:, [self._target(e) for e in active]].sum(axis=1)

    def _weights(self):
        """(graphs, sources, targets) log weights; sources: the events, "unseen", START; targets:
        the events, "unseen" (an event no graph saw)."""
        v, s, mu = len(self.vocabulary), self.smoothing, self.order_weight
        unigram = np.zeros((len(self.graphs), v + 1))
        pairs = np.zeros((len(self.graphs), v + 2, v + 1))
        for g, graph in enumerate(self.graphs):
            for e, c in graph.onsets.items():
                unigram[g, self._index[e]] = c
            for (src, dst), c in graph.transitions.items():
                pairs[g, self._source(src), self._index[dst]] = c
        p_event = (unigram + s) / (unigram.sum(axis=1, keepdims=True) + s * (v + 1))
        p_next = (pairs + s) / (pairs.sum(axis=2, keepdims=True) + s * (v + 1))
        return np.log(mu * p_next + (1.0 - mu) * p_event[:, None, :])

    def _target(self, event):
        return self._index.get(event, len(self.vocabulary))

    def _source(self, event):
        return len(self.vocabulary) + 1 if event == START else self._target(event)

    def step(self, source, event):
        """The value each graph gains when ``event`` starts after ``source`` (START for none)."""
        return self.weights[:, self._source(source), self._target(event)]

    def posteriors(self, tick_onsets, n_ticks, active_per_tick=None, dt=1.0):
        """(ticks, graphs) posteriors after each tick for [(tick, event)] onsets and the events
        active in each tick; before the first onset every action is equally likely."""
        values = np.zeros((n_ticks, len(self.graphs)))
        if self.duration_weight and active_per_tick:
            values += np.cumsum([self.active_gain(a, dt) for a in active_per_tick[:n_ticks]], axis=0)
        if tick_onsets:
            ticks = np.array([k for k, _ in tick_onsets])
            events = [e for _, e in tick_onsets]
            gains = self.weights[:, [self._source(e) for e in [START] + events[:-1]],
                                 [self._target(e) for e in events]].T
            cumulative = np.vstack([np.zeros(len(self.graphs)), np.cumsum(gains, axis=0)])
            values = values + cumulative[np.searchsorted(ticks, np.arange(n_ticks), side="right")]
        return softmax(values)

    def run(self, sequence, dt):
        """(posteriors (ticks, actions), decisions (ticks,)) over ``sequence``, like the node."""
        onsets = onsets_per_tick(sequence, dt)
        posteriors = self.posteriors(onsets, sequence.n_ticks(dt), sequence.active_per_tick(dt), dt)
        decisions = decisions_at(posteriors, self.threshold, LOG_ODDS)
        if onsets:
            decisions[:onsets[0][0]] = NONE  # nothing is known before the first onset
        else:
            decisions[:] = NONE
        return posteriors, decisions


def softmax(values):
    values = np.asarray(values, dtype=float)
    p = np.exp(values - values.max(axis=-1, keepdims=True))
    return p / p.sum(axis=-1, keepdims=True)


def build_graphs(train_seqs, dt, actions=None):
    """One EvidenceGraph per action (``actions``: also those without training sequences)."""
    actions = actions or sorted({s.action for s in train_seqs})
    return [EvidenceGraph.from_sequences(a, [s for s in train_seqs if s.action == a], dt) for a in actions]


class EvidenceRunner:
    """The node's online evidence recogniser, with engine batches' interface (simulation.BatchRunner).

    A batch accumulates the graphs' values from its start; a new batch starts every
    ``period_s`` and one older than ``max_age_s`` is retired (the youngest always stays), so
    an action that follows another is recognised from the onsets after it began. The
    decision is the youngest recognising batch's. After a tick, ``values`` (batches, graphs)
    holds the posteriors, ``ages`` (batches,) and ``reported`` (the deciding batch, else the
    most confident) describe the batches.
    """

    def __init__(self, model, dt, period_s, max_age_s):
        self.model, self.dt, self.period_s, self.max_age_s = model, dt, period_s, max_age_s
        self.reset()

    def reset(self):
        self.time = 0.0
        self.starts, self.sums, self.last = [0.0], [np.zeros(len(self.model.actions))], [None]
        self._active = ()

    def tick(self, events):
        """Advance one tick with ``events`` active; returns the decided action index or NONE."""
        if self.time - self.starts[-1] >= self.period_s - 1e-9:
            self.starts.append(self.time)
            self.sums.append(np.zeros(len(self.model.actions)))
            self.last.append(None)
        gain = self.model.active_gain(events, self.dt)
        self.sums = [values + gain for values in self.sums]
        for event in new_onsets(self._active, events):
            for b, source in enumerate(self.last):
                self.sums[b] = self.sums[b] + self.model.step(START if source is None else source, event)
                self.last[b] = event
        self._active = tuple(events)
        self.time += self.dt
        ages = self.time - np.array(self.starts)
        values = softmax(np.array(self.sums))
        decisions = decisions_at(values, self.model.threshold, LOG_ODDS)
        decisions[[source is None for source in self.last]] = NONE  # no onset seen yet
        recognising = np.flatnonzero(decisions != NONE)
        self.reported = int(recognising[-1]) if len(recognising) else int(values.max(axis=1).argmax())
        self.values, self.ages = values, ages
        keep = [i for i, age in enumerate(ages) if age <= self.max_age_s or i == len(ages) - 1]
        if len(keep) < len(ages):
            self.starts, self.sums, self.last = ([x[i] for i in keep] for x in (self.starts, self.sums, self.last))
        return int(decisions[recognising[-1]]) if len(recognising) else NONE
