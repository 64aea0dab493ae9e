"""The recogniser behind the action_recognition node, without ROS (thesis §13.2.4).

The node's three threads share one ActionRecogniser: the ROS input thread calls ``observe`` with
each frame of objects, the pool thread calls ``tick`` at the fixed rate, and the optional
plotter thread reads ``history``. They meet only under ``_lock`` (held briefly: the event
extractor, the latest events, the history) and in the pool's own lock, so a slow plot
never delays a tick.

When no frame has come for longer than the extractor's ``lost_s`` (the perception stopped),
every object is lost and the recognition is withheld: the graphs' activation only decays
without input, and its ratios (the decision) do not change, so the last action would
otherwise be claimed for tens of seconds from objects nobody sees any more.
"""
import os
import threading
from collections import deque
from dataclasses import dataclass

import numpy as np

from .batches import BatchRunner
from .decision import NONE, PARAMETERS_FILE, load_parameters, relative_values
from .engine import Pool, check_rate
from .errors import A2SNError
from .evidence import EvidenceModel, EvidenceRunner
from .evidence_files import is_evidence_dir, load_model_dir
from .graph import load_graph_dir
from .objects import KitchenObjects
from .settings import DEFAULT_DECAY, DEFAULT_RATE_HZ, THESIS_ALPHA, THESIS_BETA, Settings


@dataclass
class RecognitionState:
    """What one tick publishes (kitchen_msgs/ActionState and EventArray)."""
    actions: list
    max_values: list
    relative_values: list
    recognised: str
    confidence: float
    elapsed: float
    events: list
    event_names: list
    stale: bool = False  # no objects for longer than lost_s: nothing is recognised


def load_graphs(graphs_dir=None, master_sequences=None, train=5, seed=0, train_params=False, recogniser=None,
                **overrides):
    """Graphs and {alpha, beta, decay, rate_hz} (and ``matching`` when decision.yaml or the
    overrides give it): from a graph directory (with its decision.yaml if present) or built
    from master sequences like ``a2sn build``; ``overrides`` (None values ignored) replace
    the loaded parameters."""
    overrides = {k: v for k, v in overrides.items() if v is not None}
    if bool(graphs_dir) == bool(master_sequences):
        raise A2SNError("give exactly one of graphs_dir and master_sequences")
    if graphs_dir and is_evidence_dir(graphs_dir):
        return _evidence_model(graphs_dir, overrides)
    if master_sequences and _builds_evidence(recogniser, train_params, overrides):
        return _master_evidence_model(master_sequences, train, seed, overrides.get("rate_hz", DEFAULT_RATE_HZ))
    params = {"alpha": THESIS_ALPHA, "beta": THESIS_BETA, "decay": DEFAULT_DECAY, "rate_hz": DEFAULT_RATE_HZ}
    if graphs_dir:
        graphs = load_graph_dir(graphs_dir)
        decision_file = os.path.join(graphs_dir, PARAMETERS_FILE)
        if os.path.exists(decision_file):
            params.update(load_parameters(decision_file))
        params.update(overrides)
    else:
        # Training is loaded only when asked for: a node given a graph directory runs without it.
        from .experiments import master_graphs
        params.update(overrides)
        run = master_graphs(master_sequences, train, seed, Settings(train_params=train_params, **params))
        graphs = run.graphs
        params.update(alpha=run.params["alpha"], beta=run.params["beta"])
    Settings(**params)  # validates them
    if any(g.objects is None for g in graphs):
        raise A2SNError("the graphs carry no object list: rebuild them with a2sn build")
    return graphs, params


def _builds_evidence(recogniser, train_params, overrides):
    """``recogniser`` (evidence or states), else the thesis's states when one of their
    parameters is given, else the evidence recogniser (as ``a2sn build`` decides)."""
    if recogniser not in (None, "evidence", "states"):
        raise A2SNError("recogniser must be evidence or states, got %r" % (recogniser,))
    states_given = train_params or bool(set(overrides) - {"rate_hz"})
    if recogniser == "evidence" and states_given:
        raise A2SNError("train_params, alpha, beta and decay belong to the states recogniser")
    return recogniser == "evidence" or (recogniser is None and not states_given)


def _master_evidence_model(master_sequences, train, seed, rate_hz):
    """The evidence model ``a2sn build --master-sequences`` builds (validation generated apart)."""
    # Training is loaded only when asked for: a node given a graph directory runs without it.
    from .evidence_protocols import master_model
    from .evidence_training import fit, pooled_kinds_of
    objects, _, train_seqs, validation, _ = master_model(master_sequences, train, seed)
    model, _ = fit(train_seqs, 1.0 / check_rate(rate_hz), validation=validation, objects=objects.names,
                   pooled_kinds=pooled_kinds_of(generated=True, recorded=False))
    return model, {"rate_hz": float(rate_hz)}


def _evidence_model(graphs_dir, overrides):
    """(EvidenceModel, {rate_hz}) of an evidence graph directory; only the rate can be overridden."""
    fixed = sorted(set(overrides) - {"rate_hz"})
    if fixed:
        raise A2SNError("%s: the evidence recogniser has no %s (its decision is calibrated in decision.yaml)"
                        % (graphs_dir, ", ".join(fixed)))
    model, params = load_model_dir(graphs_dir)
    params.update(overrides)
    check_rate(params["rate_hz"])
    if model.objects is None or not model.objects:
        raise A2SNError("%s: the graphs carry no object list: rebuild them with a2sn build" % graphs_dir)
    return model, params


def object_names(graphs):
    """The object list of the thesis's graphs or of an evidence model."""
    return graphs.objects if isinstance(graphs, EvidenceModel) else graphs[0].objects


def describe(graphs, params):
    """One line on what runs: the graphs and their decision parameters."""
    if isinstance(graphs, EvidenceModel):
        return "%d evidence graphs (%s), decision at log-odds %g, %g Hz" % (
            len(graphs.actions), ", ".join(graphs.actions), graphs.threshold, params["rate_hz"])
    return "%d graphs (%s), alpha %g, beta %g, decay %g, %g Hz" % (
        len(graphs), ", ".join(g.action for g in graphs), params["alpha"], params["beta"], params["decay"],
        params["rate_hz"])


class ActionRecogniser:
    """Event extraction + a batch pool + the decision, with a short history for plotting."""

    def __init__(self, graphs, extractor, alpha=None, beta=None, decay=None, rate_hz=DEFAULT_RATE_HZ,
                 batch_period_s=10.0, max_batch_age_s=120.0, min_utility=1e-3, history_s=120.0, matching=None):
        """``graphs``: the thesis's graphs (with alpha, beta, decay) or an evidence.EvidenceModel."""
        self.dt = 1.0 / check_rate(rate_hz)
        period = batch_period_s if batch_period_s > 0 else float("inf")
        if isinstance(graphs, EvidenceModel):
            self.actions = list(graphs.actions)
            self.runner = EvidenceRunner(graphs, self.dt, period, max_batch_age_s)
        else:
            self.actions = [g.action for g in graphs]
            pool = Pool(graphs, decay, matching=matching)
            self.runner = BatchRunner(pool, self.dt, alpha, beta, period, max_batch_age_s, min_utility)
        self.objects = KitchenObjects(object_names(graphs))
        self.extractor = extractor
        self._lock = threading.Lock()
        self._events = []
        self._last_observed = None  # stamp of the last frame observed
        self._history = deque(maxlen=max(1, int(history_s / self.dt)))

    def observe(self, stamp, observations):
        """Input thread: one frame of objects; returns the active events."""
        with self._lock:  # the extractor is shared with tick (expire)
            self._last_observed = stamp
            self._events = self.extractor.update(stamp, observations)
            return list(self._events)

    def take_over(self, previous):
        """Continues the input of ``previous`` (the recogniser this one replaces): its objects' tracks,
        events and last frame time; the graphs start from their start nodes."""
        with previous._lock:
            self.extractor.adopt_tracks(previous.extractor)
            last_observed = previous._last_observed
        with self._lock:
            self._events = self.extractor.active
            self._last_observed = last_observed

    def reset(self):
        """Forgets every object, event and graph activation (the input started over)."""
        with self._lock:
            self.extractor.reset()
            self._events = []
            self._last_observed = None
            self.runner.reset()
            self._history.clear()

    def input_age(self, now):
        """Seconds from the last frame observed to ``now``; None before the first frame."""
        with self._lock:
            return None if self._last_observed is None else now - self._last_observed

    def tick(self, now=None):
        """Pool thread: one update at the fixed rate; returns what to publish. With ``now``
        (the clock of the observation stamps), objects unseen for too long are dropped and,
        without any frame for that long, nothing is recognised."""
        with self._lock:
            stale = False
            if now is not None:
                self._events = self.extractor.expire(now)
                stale = self._last_observed is not None and now - self._last_observed > self.extractor.lost_s
            events = list(self._events)
        decision = self.runner.tick(events)
        values = self.runner.values[self.runner.reported]
        rv = relative_values(values)
        with self._lock:
            self._history.append((self.runner.time, values.copy()))
        if stale:
            decision = NONE
        recognised = self.actions[decision] if decision != NONE else ""
        return RecognitionState(
            actions=list(self.actions), max_values=[float(v) for v in values],
            relative_values=[float(r) for r in rv], recognised=recognised,
            confidence=float(rv[decision]) if decision != NONE else 0.0,
            elapsed=float(self.runner.ages[self.runner.reported]),
            events=events, event_names=[self.objects.event_name(e) for e in events], stale=stale)

    def history(self):
        """Plotter thread: (times (n,), max values (n, actions)) of the recent ticks."""
        with self._lock:
            items = list(self._history)
        if not items:
            return np.zeros(0), np.zeros((0, len(self.actions)))
        return np.array([t for t, _ in items]), np.array([v for _, v in items])
