"""How far the events of labelled recordings separate their actions (``a2sn classifiers``).

The recordings' counterpart of oracle.py: no generator is known, so instead of a Bayes
oracle a few standard classifiers of the same events are run on the same folds as
``a2sn evaluate --leave-one-group-out`` (train on the other groups, forced choice on the
held-out group after 25, 50, 75 % and at the end, the label's score strictly highest). Each
sees the events whose onset falls before the end of that tick (metrics.ACCURACY_FRACTIONS):

- ``naive Bayes, onset counts``: baseline.NaiveBayes, the baseline of ``a2sn evaluate``;
- ``naive Bayes, onsets and onset pairs``: the same, plus the counts of consecutive onsets
  (the order);
- ``naive Bayes, active seconds``: multinomial on the seconds each event is active;
- ``Bernoulli, events seen``: which events occurred at all;
- ``Gaussian, active share``: per event the fraction of the time it is active;
- ``nearest neighbour, onset counts``: cosine, one neighbour.
A figure reached by none of them is unlikely to be reached by a recogniser of these events.
Beside them, the early decisions of the early naive Bayes baseline (early_baseline.py, its
threshold chosen inside each fold's training groups): TP, FP, undetected, EDT.
"""
import math
from collections import Counter

import numpy as np

from .baseline import NaiveBayes
from .engine import check_rate
from .early_baseline import NAME as EARLY_NAME, EarlyNaiveBayes
from .experiments import group_folds, group_of
from .metrics import ACCURACY_FRACTIONS, evaluate_runs
from .sequences import group_by_action, load_labelled_sequences
from .settings import DEFAULT_RATE_HZ


def _cut_times(sequence, dt):
    """Seconds at which each fraction and the end are scored (the tick metrics.evaluate uses)."""
    n = sequence.n_ticks(dt)
    ticks = [max(int(math.ceil(f * n - 1e-9)), 1) for f in ACCURACY_FRACTIONS] + [n]
    return [k * dt for k in ticks]


def _onsets_before(sequence, t):
    return [iv.event for iv in sequence.intervals if iv.start < t]


def _active_seconds(sequence, t):
    seconds = Counter()
    for iv in sequence.intervals:
        if iv.start < t:
            seconds[iv.event] += min(iv.end, t) - iv.start
    return seconds


def _onsets_and_pairs(sequence, t):
    onsets = _onsets_before(sequence, t)
    return Counter(onsets) + Counter(zip(onsets, onsets[1:]))


class _Multinomial:
    """Laplace-smoothed multinomial naive Bayes over the Counter features of ``features``."""

    def __init__(self, features, train_by_action):
        self.features = features
        self.actions = sorted(train_by_action)
        self.tables = [sum((features(s, math.inf) for s in train_by_action[a]), Counter()) for a in self.actions]
        self.vocabulary = max(len(set().union(*self.tables)), 1)

    def scores(self, sequence, t):
        x = self.features(sequence, t)
        return np.array([sum(c * math.log((table[k] + 1.0) / (sum(table.values()) + self.vocabulary))
                             for k, c in x.items()) for table in self.tables])


class _OnsetCounts:
    """baseline.NaiveBayes itself, so that this row is the evaluate command's baseline."""

    def __init__(self, train_by_action):
        self.bayes = NaiveBayes(train_by_action)

    def scores(self, sequence, t):
        return sum((self.bayes.log_likelihood(e) for e in _onsets_before(sequence, t)),
                   np.zeros(len(self.bayes.actions)))


class _Dense:
    """Classifiers of a fixed-length vector per sequence (one entry per event id)."""

    def __init__(self, train_by_action, n_events):
        self.actions = sorted(train_by_action)
        self.n_events = n_events
        self.train = [(self.actions.index(a), self.vector(s, math.inf)) for a in self.actions
                      for s in train_by_action[a]]

    def _array(self, counter, scale=1.0):
        v = np.zeros(self.n_events)
        for e, c in counter.items():
            if e < self.n_events:
                v[e] = c / scale
        return v


class _Bernoulli(_Dense):
    def vector(self, sequence, t):
        return self._array(Counter(set(_onsets_before(sequence, t)))) > 0

    def scores(self, sequence, t):
        x = self.vector(sequence, t)
        out = []
        for i in range(len(self.actions)):
            rows = [v for label, v in self.train if label == i]
            p = (np.sum(rows, axis=0) + 1.0) / (len(rows) + 2.0)
            out.append(float(np.where(x, np.log(p), np.log1p(-p)).sum()))
        return np.array(out)


class _GaussianShare(_Dense):
    def vector(self, sequence, t):
        return self._array(_active_seconds(sequence, t), max(min(t, sequence.duration), 1e-9))

    def scores(self, sequence, t):
        x = self.vector(sequence, t)
        spread = np.var([v for _, v in self.train], axis=0).mean() * 0.1 + 1e-3  # keeps rare events finite
        out = []
        for i in range(len(self.actions)):
            rows = np.array([v for label, v in self.train if label == i])
            var = rows.var(axis=0) + spread
            out.append(float((-0.5 * (x - rows.mean(axis=0)) ** 2 / var - 0.5 * np.log(var)).sum()))
        return np.array(out)


class _NearestNeighbour(_Dense):
    def vector(self, sequence, t):
        v = self._array(Counter(_onsets_before(sequence, t)))
        return v / (np.linalg.norm(v) or 1.0)

    def scores(self, sequence, t):
        x = self.vector(sequence, t)
        out = np.full(len(self.actions), -np.inf)
        for label, v in self.train:
            out[label] = max(out[label], float(v @ x))
        return out


CLASSIFIERS = (
    ("naive Bayes, onset counts", lambda train, n: _OnsetCounts(train)),
    ("naive Bayes, onsets and onset pairs", lambda train, n: _Multinomial(_onsets_and_pairs, train)),
    ("naive Bayes, active seconds", lambda train, n: _Multinomial(_active_seconds, train)),
    ("Bernoulli, events seen", _Bernoulli),
    ("Gaussian, active share", _GaussianShare),
    ("nearest neighbour, onset counts", _NearestNeighbour),
)


def _strictly_right(scores, label):
    others = np.delete(scores, label)
    return bool(others.size == 0 or scores[label] > others.max())


def classifiers_protocol(csv_path, rule, rate_hz=DEFAULT_RATE_HZ, progress=None):
    """Leave-one-group-out forced-choice accuracies of CLASSIFIERS (a JSON-ready dict)."""
    dt = 1.0 / check_rate(rate_hz)
    objects, (sequences,) = load_labelled_sequences(csv_path)
    actions = sorted({s.action for s in sequences})
    n_events = 10 * (len(objects) + 1)
    keys = ["accuracy_at_%d" % round(100 * f) for f in ACCURACY_FRACTIONS] + ["accuracy_at_end"]
    right = {name: np.zeros((len(sequences), len(keys)), dtype=bool) for name, _ in CLASSIFIERS}
    index = {id(s): i for i, s in enumerate(sequences)}
    early_tests, early_runs = [], []
    for _, held_out, train_seqs in group_folds(sequences, rule, progress):
        train_by_action = group_by_action(train_seqs)
        early = EarlyNaiveBayes(train_seqs, dt, lambda s: group_of(s, rule))
        early_tests += held_out
        early_runs += [early.run(s, dt) for s in held_out]
        for name, make in CLASSIFIERS:
            classifier = make(train_by_action, n_events)
            for s in held_out:
                right[name][index[id(s)]] = [_strictly_right(classifier.scores(s, t), actions.index(s.action))
                                             for t in _cut_times(s, dt)]
    rows = [dict({k: float(right[name][:, j].mean()) for j, k in enumerate(keys)}, name=name)
            for name, _ in CLASSIFIERS]
    missed_by_all = [s.name for i, s in enumerate(sequences) if not any(right[n][i, -1] for n, _ in CLASSIFIERS)]
    early = evaluate_runs([p for p, _ in early_runs], [d for _, d in early_runs],
                          [actions.index(s.action) for s in early_tests], [s.duration for s in early_tests], dt)
    return {"protocol": "leave-one-group-out", "group_rule": rule, "n_tests": len(sequences),
            "rate_hz": rate_hz, "classifiers": rows, "missed_at_end_by_all": missed_by_all,
            "early_baseline": dict(early, name=EARLY_NAME)}
