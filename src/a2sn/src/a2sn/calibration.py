"""Calibrated early decisions: a confidence threshold chosen on training data alone.

Used by the early naive Bayes baseline (early_baseline.py, on the posterior) and the evidence
recogniser (evidence.py, on its log-odds). A recogniser produces per-tick posteriors over the
actions; it decides at the first tick whose confidence reaches the threshold: the highest
posterior (POSTERIOR) or its log-odds against all other actions together (LOG_ODDS, the same
order but with resolution where the posterior rounds to 1: log-likelihood evidence piles up). The threshold is the one of
the scale's candidates that gives the best TP - 0.25 EDT on validation sequences (held out of
the training folds, never the tests) while keeping their false positives at most
MAX_FALSE_POSITIVES, counted as (k + 1) / (n + 2): a wrong decision not seen among n
sequences is still possible. A tie goes to the lower threshold (earlier decisions).

Validation folds (``inner_folds``): leave-one-group-out over the training groups when the
sequences carry a group rule with at least two groups, else K_FOLDS folds dealt round-robin
within each action (stratified, deterministic).
"""
import numpy as np

from .confidence import MAX_FALSE_POSITIVES, POSTERIOR, decisions_at
from .decision import NONE
from .metrics import evaluate_runs, first_decisions, pad_traces

EDT_COST = 0.25  # an early decision is worth a quarter of a sequence, as in training.py's objective
K_FOLDS = 5


def threshold_figures(posteriors, labels, durations, dt, threshold, scale=POSTERIOR):
    """metrics.evaluate_runs of the decisions at ``threshold``."""
    decisions = [decisions_at(p, threshold, scale) for p in posteriors]
    return evaluate_runs(posteriors, decisions, labels, durations, dt)


def choose_threshold(posteriors, labels, durations, dt, scale=POSTERIOR, max_false_positives=MAX_FALSE_POSITIVES):
    """The threshold of the best TP - EDT_COST x EDT among the candidates whose false positives
    keep the bound (see the module doc); the highest candidate when none does or there is no
    validation sequence."""
    best, n = None, len(labels)
    if not n:
        return scale.thresholds[-1]
    padded, lengths = pad_traces(posteriors, fill=1.0 / np.shape(posteriors[0])[1])
    flat = padded.reshape(-1, padded.shape[2])
    confidence = scale.measure(flat).reshape(padded.shape[:2])
    best_action = flat.argmax(axis=1).reshape(padded.shape[:2])
    for t in scale.thresholds:
        decisions = np.where(confidence >= t, best_action, NONE)
        _, _, tp, fp, edt = first_decisions(decisions, lengths, labels, durations, dt)
        score = tp.mean() - EDT_COST * (edt[tp].mean() if tp.any() else 1.0)
        if (fp.sum() + 1) / (n + 2) <= max_false_positives + 1e-12 and (best is None or score > best[1] + 1e-12):
            best = (t, score)
    return best[0] if best else scale.thresholds[-1]


def inner_folds(sequences, group=None):
    """[(training, validation)] splits of ``sequences`` (see the module doc); ``group`` maps a
    sequence to its group, or is None."""
    if group is not None:
        groups = sorted({group(s) for s in sequences})
        if len(groups) >= 2:
            return [([s for s in sequences if group(s) != g], [s for s in sequences if group(s) == g])
                    for g in groups]
    fold_of = {}
    for action in sorted({s.action for s in sequences}):
        for i, s in enumerate(s for s in sequences if s.action == action):
            fold_of[id(s)] = i % K_FOLDS
    folds = [([s for s in sequences if fold_of[id(s)] != k], [s for s in sequences if fold_of[id(s)] == k])
             for k in range(K_FOLDS)]
    return [(train, held_out) for train, held_out in folds if held_out]


def usable(folds):
    """The folds with a validation sequence whose action has training sequences in the fold."""
    return [(training, validation) for training, validation in folds
            if {s.action for s in validation} & {s.action for s in training}]


def validation_folds(sequences, group=None, validation=None):
    """[(training, validation)]: all of ``sequences`` against ``validation`` when it is given
    (sequences generated apart), else inner_folds."""
    return usable([(sequences, validation)] if validation is not None else inner_folds(sequences, group))


def validation_labels(training, validation, actions):
    """Validation sequences whose action has training sequences in the fold, and their labels."""
    known = {s.action for s in training}
    kept = [s for s in validation if s.action in known]
    return kept, [actions.index(s.action) for s in kept]
