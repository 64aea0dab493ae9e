"""The fast A2SN runner: every graph of a pool compiled into one sparse structure (thesis §13.2.3).

Update rule per tick (thesis A2SN_RUN.update): every edge whose trigger event is active sends
``value(source) * weight * factor`` to its destination; the messages are computed from the
values before the tick (all edges fire at once) and added to the destination values; then
every node, start node included, is multiplied by the decay factor:

    v <- decay * (v + sum over active events e of M_e v)

where ``M_e`` holds ``weight * factor`` of the edges triggered by ``e``. Values accumulate:
a node keeps its value while it sends (the start node only decays, §13.2.3 "Input handling").
Nothing loops over nodes in Python; a tick costs one sparse product per active event.

Several *batches* (columns of the value matrix) can run side by side over the same graphs,
each started at its own time (§13.2.3 "Consecutive Action Recognition", see batches.py).

``matching=NearestMatching(...)`` replaces the exact rule for recordings: activation no
longer has to follow an edge out of the exact observed state, see NearestMatching.
"""
import threading
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from .confusion_matrix import load_confusion
from .errors import A2SNError
from .graph import check_pool_graphs
from .objects import KitchenObjects


def check_decay(decay):
    if isinstance(decay, bool) or not isinstance(decay, (int, float)) or not 0.0 < decay < 1.0:
        raise A2SNError("decay must be in (0, 1), got %r" % (decay,))
    return float(decay)


def check_rate(rate_hz):
    if isinstance(rate_hz, bool) or not isinstance(rate_hz, (int, float)) or not 0.0 < rate_hz < float("inf"):
        raise A2SNError("rate must be a number of Hz > 0, got %r" % (rate_hz,))
    return float(rate_hz)


@dataclass(frozen=True)
class NearestMatching:
    """Match the observed state to the nearest known state(s) instead of the identical one.

    Each batch keeps its observed state: the multiset of event onsets (an event becoming
    active) since the batch started. Every tick, each node n gets the match score

        q_n = sum_e w_e min(s_e, n_e) - missing_penalty * sum_e w_e max(n_e - s_e, 0)

    (s observed counts, n_e the node's counts, w_e the weight of the graph's edges triggered
    by e, i.e. the learned edge weights). The nodes of highest score of each graph (ties all)
    receive q_n when it is > 0, then every node decays: ``v <- decay * (v + q)``. Onsets the
    graph has never seen (unexpected events) earn nothing; a node's events not observed yet
    (missed events, other orders) only lower its score; with ``count_repeats`` False both
    counts are capped at 1, so repeated events are tolerated. maxNodeVal is the highest value
    without the depth correction: q already grows with the events matched.

    ``confusion`` (a confusion-matrix YAML, confusion_matrix.load_confusion) makes the match aware of the
    perception's mistakes: an observed event of object o' counts for a node's event of object o
    (same kind) by the likelihood ratio P(o' | o) / max_f P(o' | f), 1 for o' = o without
    confusion; s_e above is then the best such count over the observed events.
    """
    missing_penalty: float = 0.25
    count_repeats: bool = False
    confusion: str = None

    def __post_init__(self):
        if isinstance(self.missing_penalty, bool) or not isinstance(self.missing_penalty, (int, float)) \
                or not 0.0 <= self.missing_penalty < float("inf"):
            raise A2SNError("missing penalty must be a number >= 0, got %r" % (self.missing_penalty,))

    def to_dict(self):
        doc = {"mode": "nearest", "missing_penalty": float(self.missing_penalty),
               "count_repeats": bool(self.count_repeats)}
        if self.confusion:
            doc["confusion"] = self.confusion
        return doc


def matching_to_dict(matching):
    """decision.yaml's ``matching`` for None (exact) or a NearestMatching."""
    return matching.to_dict() if matching is not None else {"mode": "exact"}


def matching_from_dict(doc):
    """None (exact, the thesis) or a NearestMatching from decision.yaml's ``matching``."""
    if doc is None or doc == "exact" or (isinstance(doc, dict) and doc.get("mode") == "exact"):
        return None
    if not isinstance(doc, dict) or doc.get("mode") != "nearest":
        raise A2SNError("matching must be exact or {mode: nearest, missing_penalty, count_repeats}")
    return NearestMatching(doc.get("missing_penalty", 0.25), bool(doc.get("count_repeats", False)),
                           doc.get("confusion"))


class Pool:
    """The competing graphs of one recognition run. Thread-safe: one lock guards all state.

    ``matching`` None is the thesis's exact rule, a NearestMatching the tolerant one.
    """

    def __init__(self, graphs, decay=0.9, n_batches=1, matching=None):
        self.graphs = list(graphs)
        if not self.graphs:
            raise A2SNError("a pool needs at least one graph")
        check_pool_graphs(self.graphs)
        self.actions = [g.action for g in self.graphs]
        self.decay = check_decay(decay)
        sizes = [g.n_nodes for g in self.graphs]
        self.offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
        self.n_nodes = int(self.offsets[-1])
        depth = np.zeros(self.n_nodes)
        src, dst, trig, val = [], [], [], []
        for off, g in zip(self.offsets, self.graphs):
            for n, d in g.graph.nodes(data="depth"):
                depth[off + n] = d
            for u, v, d in g.graph.edges(data=True):
                src.append(off + u)
                dst.append(off + v)
                trig.append(d["trigger"])
                val.append(d["weight"] * d["factor"])
        self.n_edges = len(src)
        # Depth correction of the decision function (§12.3.1); the start node (depth 0) is left out.
        self.inv_depth = np.divide(1.0, depth, out=np.zeros_like(depth), where=depth > 0)
        src, dst, trig, val = map(np.asarray, (src, dst, trig, val))
        self._by_trigger = {}
        for event in np.unique(trig):
            sel = trig == event
            rows, row_of_edge = np.unique(dst[sel], return_inverse=True)
            matrix = sp.csr_matrix((val[sel], (row_of_edge, src[sel])), shape=(len(rows), self.n_nodes))
            self._by_trigger[int(event)] = (rows, matrix)
        self.events = sorted(self._by_trigger)
        self.matching = matching
        if matching is not None:
            self._compile_nearest()
        self._lock = threading.Lock()
        self._active = ()
        self._values = None
        self.reset(n_batches)

    def _compile_nearest(self):
        """Dense node-state counts and per-graph event weights for NearestMatching."""
        column = {e: i for i, e in enumerate(self.events)}
        cap = None if self.matching.count_repeats else 1
        self._node_counts = np.zeros((self.n_nodes, len(self.events)))
        self._event_weights = np.zeros((self.n_nodes, len(self.events)))
        self._not_start = np.ones(self.n_nodes, dtype=bool)
        self._not_start[self.offsets[:-1]] = False
        for off, g in zip(self.offsets, self.graphs):
            weight = {}
            for _, _, d in g.graph.edges(data=True):
                weight[d["trigger"]] = max(weight.get(d["trigger"], 0.0), d["weight"])
            rows = slice(off, off + g.n_nodes)
            for e, w in weight.items():
                self._event_weights[rows, column[e]] = w
            for n, state in g.graph.nodes(data="state"):
                for e in set(state.events):
                    count = state.count(e)
                    self._node_counts[off + n, column[e]] = count if cap is None else min(count, cap)
        self._column = column
        self._cap = cap
        self._could_be = self._confusion_ratios() if self.matching.confusion else None
        weighted = self._node_counts * self._event_weights
        self._weighted_counts = sp.csr_matrix(weighted)
        self._weighted_totals = weighted.sum(axis=1)

    def _confusion_ratios(self):
        """(observed event, node event) likelihood ratios of NearestMatching.confusion."""
        if self.graphs[0].objects is None:
            raise A2SNError("matching with a confusion matrix needs graphs that carry their object list")
        confusion = load_confusion(self.matching.confusion, KitchenObjects(self.graphs[0].objects))
        objects = sorted({e // 10 for e in self.events})
        likelihood = np.eye(len(objects))  # likelihood[true, observed]
        for i, obj in enumerate(objects):
            if obj in confusion:
                targets, p = confusion[obj]
                likelihood[i] = [p[list(targets).index(o)] if o in targets else 0.0 for o in objects]
        best = likelihood.max(axis=0)
        ratio = np.divide(likelihood, best, out=np.zeros_like(likelihood), where=best > 0).T  # [observed, true]
        index = {o: i for i, o in enumerate(objects)}
        return np.array([[ratio[index[a // 10], index[b // 10]] if a % 10 == b % 10 else 0.0
                          for b in self.events] for a in self.events])

    # ------------------------------------------------------------------ running
    def update_events(self, events):
        """Set the events active from now on (replaces the previous set)."""
        active = tuple(sorted({int(e) for e in events}))
        with self._lock:
            self._active = active

    def update(self):
        """One tick of the activation spreading rule (module docstring)."""
        if self.matching is not None:
            return self._update_nearest()
        with self._lock:
            values = self._values
            messages = [(rows, matrix @ values) for rows, matrix in
                        (self._by_trigger[e] for e in self._active if e in self._by_trigger)]
            for rows, message in messages:
                values[rows] += message
            values *= self.decay

    def _update_nearest(self):
        """One tick of NearestMatching (its docstring): onsets into the observed states, the
        best-matching nodes of each graph receive their score, everything decays."""
        with self._lock:
            onsets = [self._column[e] for e in self._active if e in self._column and e not in self._previous]
            self._previous = set(self._active)
            self._observed[onsets] += 1
            if self._cap is not None:
                np.minimum(self._observed, self._cap, out=self._observed)
            observed = self._observed
            if self._could_be is not None:
                observed = (observed[:, None, :] * self._could_be[:, :, None]).max(axis=0)
            if self._cap == 1:  # counts <= 1: min(n, s) = n s, a single sparse product
                matched = self._weighted_counts @ observed
                missing = self._weighted_totals[:, None] - matched
            else:
                counts, weights = self._node_counts[:, :, None], self._event_weights[:, :, None]
                matched = (weights * np.minimum(counts, observed[None, :, :])).sum(axis=1)
                missing = (weights * np.maximum(counts - observed[None, :, :], 0.0)).sum(axis=1)
            score = matched - self.matching.missing_penalty * missing  # (nodes, batches)
            score[~self._not_start] = -np.inf
            best = np.maximum.reduceat(score, self.offsets[:-1], axis=0)
            nearest = (score == np.repeat(best, np.diff(self.offsets), axis=0)) & (score > 0)
            self._values += np.where(nearest, score, 0.0)
            self._values *= self.decay

    def reset(self, n_batches=1):
        """New run: start nodes 1, all other nodes 0, ``n_batches`` batches, no active event."""
        with self._lock:
            self._values = np.zeros((self.n_nodes, n_batches))
            self._values[self.offsets[:-1]] = 1.0
            self._active = ()
            self._previous = set()
            self._observed = np.zeros((len(self.events), n_batches))

    def add_batch(self):
        """Start one more batch (a fresh activation wave); returns its column index. Under
        NearestMatching its observed state starts with the events active now."""
        with self._lock:
            column = np.zeros((self.n_nodes, 1))
            column[self.offsets[:-1]] = 1.0
            self._values = np.hstack([self._values, column])
            observed = np.zeros((len(self.events), 1))
            if self.matching is not None:
                observed[[self._column[e] for e in self._previous if e in self._column]] = 1.0
            self._observed = np.hstack([self._observed, observed])
            return self._values.shape[1] - 1

    def remove_batches(self, columns):
        with self._lock:
            self._values = np.delete(self._values, list(columns), axis=1)
            self._observed = np.delete(self._observed, list(columns), axis=1)

    # ------------------------------------------------------------------ reading
    @property
    def n_batches(self):
        with self._lock:
            return self._values.shape[1]

    @property
    def active_events(self):
        with self._lock:
            return self._active

    def values(self, graph=None, batch=0):
        """Copy of the node values, of one graph (its node ids index the result) or of all."""
        with self._lock:
            column = self._values[:, batch]
            if graph is None:
                return column.copy()
            return column[self.offsets[graph]:self.offsets[graph + 1]].copy()

    def max_values(self):
        """maxNodeVal per graph (§12.3): highest depth-corrected value, shape (graphs, batches)."""
        with self._lock:
            if self.matching is None:
                corrected = self._values * self.inv_depth[:, None]
            else:  # no depth correction (NearestMatching), start nodes left out all the same
                corrected = np.where(self._not_start[:, None], self._values, 0.0)
        return np.maximum.reduceat(corrected, self.offsets[:-1], axis=0)
