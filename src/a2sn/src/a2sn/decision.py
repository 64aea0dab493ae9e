"""The A2SN decision function (thesis §12.3).

maxNodeVal_i is graph i's highest depth-corrected node value (engine.Pool.max_values).
Action i is recognised when, against the strongest other graph j,

    RV_ij = (maxNodeVal_i - maxNodeVal_j) / maxNodeVal_j >= alpha   and   maxNodeVal_i >= beta.

Checking the strongest other graph is the same as checking every other graph. Edge cases,
chosen so that at most one action is recognised at a time:
- a tie (RV = 0) recognises nothing, even with alpha = 0;
- every other graph at 0 and graph i above 0: RV = +inf (i dominates);
- a single graph: only the beta condition applies.
"""
import math

import numpy as np
import yaml

from .engine import check_decay, check_rate, matching_from_dict
from .errors import A2SNError
from .yaml_files import load_yaml, reject_unknown_keys

NONE = -1  # "no action recognised" in decision arrays


def check_parameters(alpha, beta):
    """alpha >= 0 and beta > 0 (the thesis writes 1 >= alpha >= 0 but runs alpha = 5)."""
    for name, value in (("alpha", alpha), ("beta", beta)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise A2SNError("%s must be a finite number, got %r" % (name, value))
    if alpha < 0:
        raise A2SNError("alpha must be >= 0, got %g" % alpha)
    if beta <= 0:
        raise A2SNError("beta must be > 0, got %g" % beta)
    return float(alpha), float(beta)


def best_and_relative(max_values):
    """Per row of ``max_values`` (..., graphs): best graph index, its value and its RV.

    RV is against the strongest other graph: +inf when all others are 0 and the best is
    above 0, 0 for ties and all-zero rows, +inf for a single graph with a value above 0.
    """
    m = np.asarray(max_values, dtype=float)
    best = np.argmax(m, axis=-1)
    top = np.take_along_axis(m, best[..., None], axis=-1)[..., 0]
    if m.shape[-1] > 1:
        second = np.partition(m, -2, axis=-1)[..., -2]
    else:
        second = np.zeros_like(top)
    with np.errstate(divide="ignore", invalid="ignore"):
        rv = np.where(second > 0, (top - second) / second, np.where(top > 0, np.inf, 0.0))
    return best, top, rv


def relative_values(max_values):
    """RV of every graph against its strongest other graph (ActionState.relative_values)."""
    m = np.asarray(max_values, dtype=float)
    if m.size == 1:
        return np.where(m > 0, np.inf, 0.0)
    order = np.sort(m)
    others = np.where(m == order[-1], order[-2], order[-1])
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(others > 0, (m - others) / others, np.where(m > 0, np.inf, 0.0))


def decide(max_values, alpha, beta):
    """Index of the recognised graph, or None."""
    best, top, rv = best_and_relative(np.asarray(max_values, dtype=float)[None, :])
    recognised = rv[0] > 0 and rv[0] >= alpha and top[0] >= beta
    return int(best[0]) if recognised else None


def decide_trace(trace, alpha, beta):
    """Decisions for every tick of a (ticks, graphs) trace: graph index or NONE."""
    best, top, rv = best_and_relative(trace)
    return np.where((rv > 0) & (rv >= alpha) & (top >= beta), best, NONE)


PARAMETERS_FILE = "decision.yaml"
#: Keys of decision.yaml; gamma, trained and how the graphs were weighted and saw the
#: perception (experiments.training_perception) are for information only.
PARAMETER_KEYS = ("alpha", "beta", "decay", "rate_hz", "matching", "gamma", "trained", "event_weights",
                  "train_confusion", "train_copies")
MATCHING_KEYS = ("mode", "missing_penalty", "count_repeats", "confusion")


def save_parameters(path, alpha, beta, decay, rate_hz, **extra):
    """Write the run parameters that go with a graph directory (read by load_parameters)."""
    doc = dict(alpha=float(alpha), beta=float(beta), decay=float(decay), rate_hz=float(rate_hz), **extra)
    with open(path, "w") as f:
        yaml.safe_dump(doc, f, sort_keys=False)


def load_parameters(path):
    """{alpha, beta, decay, rate_hz} from a decision.yaml, validated, and ``matching`` (None
    for exact, else an engine.NearestMatching) when the file has it."""
    doc = load_yaml(path)
    if not isinstance(doc, dict) or not {"alpha", "beta", "decay", "rate_hz"} <= set(doc):
        raise A2SNError("%s: needs alpha, beta, decay and rate_hz" % path)
    reject_unknown_keys(doc, PARAMETER_KEYS, path)
    if isinstance(doc.get("matching"), dict):
        reject_unknown_keys(doc["matching"], MATCHING_KEYS, "%s: matching" % path)
        if not isinstance(doc["matching"].get("count_repeats", False), bool):
            raise A2SNError("%s: matching: count_repeats must be true or false" % path)
    try:
        alpha, beta = check_parameters(doc["alpha"], doc["beta"])
        decay = check_decay(doc["decay"])
        rate = check_rate(doc["rate_hz"])
        matching = {"matching": matching_from_dict(doc["matching"])} if "matching" in doc else {}
    except A2SNError as e:
        raise A2SNError("%s: %s" % (path, e)) from None
    return dict({"alpha": alpha, "beta": beta, "decay": decay, "rate_hz": rate}, **matching)
