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
- repeats are bursty (``burstiness`` w): a performance that handled an object once tends to
  handle it again whatever the action, so a repeat is weaker evidence than a first onset.
  P(e | action) becomes the Polya (Dirichlet-compound) predictive
  (P(e | action) + w c_e) / (1 + w n), c_e the onsets of e seen so far in the sequence, n all
  of them; w = 0 is the multinomial (every repeat counts in full). Without it naive evidence
  piles up over a recording's dozens of repeats, wrong actions reach a high confidence late,
  and the threshold that keeps them out holds back the early decisions;
- kinds may be pooled (``pooled_kinds``): whether an object is seen moving depends on how the
  sequences were observed (the frame rate, the hand hiding what it lifts) as much as on the
  action, and an action taught from recordings that saw no moving event would otherwise gain on
  every present event against one generated from master sequences with all of its moving events.
  P(e | action) is then P(kind of e) P(e | kind, action), the share of each kind from all actions
  together (evidence_training.pooled_kinds_of says when);
- the graphs' values are log-likelihoods, so their softmax is the posterior of each action
  given the onsets so far (uniform prior). An action is recognised while its posterior is at
  least the calibrated threshold (calibration.py).

Every number is chosen on the training sequences alone (evidence_training.fit): ``s``, ``mu``, ``w`` (and
the pooled kinds of recordings) by the
forced-choice accuracy at 25/50/75 % and at the end and the early true positives on
validation folds held out of the training sequences (nested cross-validation: inner
leave-one-group-out, or stratified folds), the threshold for at most 5 % false positives on
the same held-out sequences. The objective is the mean forced-choice accuracy + TP - 0.25 EDT
(training.py's weight of the EDT). mu = w = 0 is naive Bayes over the onsets.

Onsets of a labelled sequence are its intervals' starts (a repeat is a new interval, even
one right after the last); the node, which sees only the events active in each tick, takes
an event active now and not in the tick before as an onset (``new_onsets``).
"""
import math
from collections import Counter
from dataclasses import dataclass

import numpy as np

from .confidence import LOG_ODDS, decisions_at
from .decision import NONE

START = 0  # the start node's "event": no event id is 0 (ids are object id x 10 + kind >= 11)

def new_onsets(previous_active, active):
    """Events of ``active`` that were not in ``previous_active``, by event id."""
    return sorted(set(active) - set(previous_active))


def repeats_so_far(events):
    """(c, n) per onset of ``events``: the onsets of the same event before it, and all before it."""
    seen, repeats = Counter(), []
    for e in events:
        repeats.append(seen[e])
        seen[e] += 1
    return np.array(repeats, dtype=float), np.arange(len(repeats), dtype=float)


def onsets_per_tick(sequence, dt):
    """[(tick, event)] of the onsets of ``sequence``: each interval's start, in the tick it
    falls in, in the order they start (as baseline.NaiveBayes reads them)."""
    return [(int(math.floor(iv.start / dt)), iv.event) for iv in sequence.intervals]


@dataclass(frozen=True)
class Observed:
    """What a labelled sequence shows the recogniser offline, as arrays (``observe``): training
    runs each validation sequence under every candidate, so it is worked out once."""
    n_ticks: int
    onset_ticks: np.ndarray  # (onsets,) the tick of each onset, in order
    events: np.ndarray  # (onsets,) their events
    repeats: np.ndarray  # (onsets,) onsets of the same event before each
    n_before: np.ndarray  # (onsets,) all onsets before each
    active_ticks: np.ndarray  # (pairs,) tick of each (tick, event active in it) pair
    active_events: np.ndarray  # (pairs,) its event


def observe(sequence, dt):
    onsets = onsets_per_tick(sequence, dt)
    events = [e for _, e in onsets]
    active = [(k, e) for k, tick in enumerate(sequence.active_per_tick(dt)) for e in tick]
    return Observed(sequence.n_ticks(dt), np.array([k for k, _ in onsets], dtype=int), np.array(events, dtype=int),
                    *repeats_so_far(events), np.array([k for k, _ in active], dtype=int),
                    np.array([e for _, e in active], dtype=int))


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
    """The graphs of all actions with their weights for one smoothing ``s``, order weight ``mu``,
    duration weight ``nu``, burstiness ``w`` and pooled kinds or not."""

    def __init__(self, graphs, smoothing, order_weight, duration_weight=0.0, threshold=None, objects=None,
                 burstiness=0.0, pooled_kinds=False):
        if not graphs:
            raise ValueError("no graphs")
        self.graphs = sorted(graphs, key=lambda g: g.action)
        self.actions = [g.action for g in self.graphs]
        self.smoothing, self.order_weight, self.threshold = float(smoothing), float(order_weight), threshold
        self.duration_weight, self.burstiness = float(duration_weight), float(burstiness)
        self.pooled_kinds = bool(pooled_kinds)
        self.objects = list(objects) if objects is not None else None
        self.vocabulary = sorted(set().union(*(g.events for g in self.graphs)))
        self._sorted_vocabulary = np.array(self.vocabulary, dtype=int)
        # (events + unseen, kinds + 1): each target's kind (present, moving); "unseen" is a kind of its own
        kinds = sorted({e % 10 for e in self.vocabulary})
        self._kind_of_target = np.eye(len(kinds) + 1)[[kinds.index(e % 10) for e in self.vocabulary] + [len(kinds)]]
        self.weights = self._weights()
        self.per_second = self._per_second()

    def _per_second(self):
        """(graphs, events + unseen) value per second an event is active: duration_weight x
        log P(event | action) of the active seconds (smoothed as the onsets)."""
        seconds = np.zeros((len(self.graphs), len(self.vocabulary) + 1))
        for g, graph in enumerate(self.graphs):
            seconds[g, self._targets(list(graph.active_s))] = list(graph.active_s.values())
        return self.duration_weight * np.log(self._smoothed(seconds, seconds.sum(axis=0)))

    def active_gain(self, active, dt):
        """The value each graph gains from the events ``active`` during one tick of ``dt``."""
        return dt * self.per_second[:, self._targets(list(active))].sum(axis=1)

    def _weights(self):
        """(graphs, sources, targets) log weights of first onsets; sources: the events, "unseen",
        START; targets: the events, "unseen" (an event no graph saw). Keeps P(e | action) and
        P(e | source, action) for the repeats (``gains``)."""
        v, mu = len(self.vocabulary), self.order_weight
        unigram = np.zeros((len(self.graphs), v + 1))
        pairs = np.zeros((len(self.graphs), v + 2, v + 1))
        for g, graph in enumerate(self.graphs):
            unigram[g, self._targets(list(graph.onsets))] = list(graph.onsets.values())
            if graph.transitions:
                sources, targets = np.array(list(graph.transitions), dtype=int).T
                pairs[g, self._sources(sources), self._targets(targets)] = list(graph.transitions.values())
        self.p_event = self._smoothed(unigram, unigram.sum(axis=0))
        self.p_next = self._smoothed(pairs, unigram.sum(axis=0))
        return np.log(mu * self.p_next + (1.0 - mu) * self.p_event[:, None, :])

    def _smoothed(self, counts, all_actions):
        """Distributions over the targets (last axis) of ``counts``, Laplace-smoothed by ``s``. With
        pooled kinds (module docstring) the share of each kind is that of ``all_actions``' counts
        (targets,), and ``counts`` only say which event of that kind."""
        s = self.smoothing
        if not self.pooled_kinds:
            return (counts + s) / (counts.sum(axis=-1, keepdims=True) + s * counts.shape[-1])
        kind = self._kind_of_target
        targets_of_kind = kind.sum(axis=0)
        share = (all_actions @ kind + s * targets_of_kind) / (all_actions.sum() + s * counts.shape[-1])
        within = (counts + s) / ((counts @ kind + s * targets_of_kind) @ kind.T)
        return share @ kind.T * within

    def gains(self, sources, events, repeats, n_before):
        """(onsets, graphs) values gained by onsets of ``events`` after ``sources`` (START for
        none), ``repeats`` and ``n_before`` the onsets seen before each (repeats_so_far)."""
        src, dst = self._sources(sources), self._targets(events)
        if not self.burstiness:
            return self.weights[:, src, dst].T
        w, mu = self.burstiness, self.order_weight
        bursty = (self.p_event[:, dst] + w * np.asarray(repeats)) / (1.0 + w * np.asarray(n_before))
        return np.log(mu * self.p_next[:, src, dst] + (1.0 - mu) * bursty).T

    def _targets(self, events):
        """The target index of each of ``events``: its place in the vocabulary, else "unseen"."""
        events = np.asarray(events, dtype=int)
        if not self.vocabulary:
            return np.zeros(len(events), dtype=int)
        index = np.minimum(np.searchsorted(self._sorted_vocabulary, events), len(self.vocabulary) - 1)
        return np.where(self._sorted_vocabulary[index] == events, index, len(self.vocabulary))

    def _sources(self, events):
        """The source index of each of ``events``: _targets, START after "unseen"."""
        events = np.asarray(events, dtype=int)
        return np.where(events == START, len(self.vocabulary) + 1, self._targets(events))

    def step(self, source, event, repeats=0, n_before=0):
        """The value each graph gains when ``event`` starts after ``source`` (START for none),
        ``repeats`` of its onsets among the ``n_before`` seen before."""
        return self.gains([source], [event], [repeats], [n_before])[0]

    def posteriors(self, observed, dt):
        """(ticks, graphs) posteriors after each tick of an ``observe``d sequence; before the
        first onset every action is equally likely."""
        n_ticks, n_graphs = observed.n_ticks, len(self.graphs)
        values = np.zeros((n_ticks, n_graphs))
        if self.duration_weight and len(observed.active_ticks):
            per_pair = self.per_second[:, self._targets(observed.active_events)]
            per_tick = np.stack([np.bincount(observed.active_ticks, weights=w, minlength=n_ticks)[:n_ticks]
                                 for w in per_pair], axis=1)
            values += dt * np.cumsum(per_tick, axis=0)
        if len(observed.events):
            sources = np.concatenate([[START], observed.events[:-1]])
            gains = self.gains(sources, observed.events, observed.repeats, observed.n_before)
            cumulative = np.vstack([np.zeros(n_graphs), np.cumsum(gains, axis=0)])
            values = values + cumulative[np.searchsorted(observed.onset_ticks, np.arange(n_ticks), side="right")]
        return softmax(values)

    def run(self, sequence, dt):
        """(posteriors (ticks, actions), decisions (ticks,)) over ``sequence``, like the node."""
        observed = observe(sequence, dt)
        posteriors = self.posteriors(observed, dt)
        decisions = decisions_at(posteriors, self.threshold, LOG_ODDS)
        if len(observed.events):
            decisions[:observed.onset_ticks[0]] = NONE  # nothing is known before the first onset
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
        self.seen = [Counter()]  # per batch: onsets of each event since it started
        self._active = ()

    def tick(self, events):
        """Advance one tick with ``events`` active; returns the decided action index or NONE."""
        if self.time - self.starts[-1] >= self.period_s - 1e-9:
            self.starts.append(self.time)
            self.sums.append(np.zeros(len(self.model.actions)))
            self.last.append(None)
            self.seen.append(Counter())
        gain = self.model.active_gain(events, self.dt)
        self.sums = [values + gain for values in self.sums]
        for event in new_onsets(self._active, events):
            for b, source in enumerate(self.last):
                seen = self.seen[b]
                self.sums[b] = self.sums[b] + self.model.step(START if source is None else source, event,
                                                              seen[event], sum(seen.values()))
                self.last[b] = event
                seen[event] += 1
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
            self.starts, self.sums, self.last, self.seen = ([x[i] for i in keep]
                                                            for x in (self.starts, self.sums, self.last, self.seen))
        return int(decisions[recognising[-1]]) if len(recognising) else NONE
