"""Training of the evidence recogniser (evidence.py): every number chosen on held-out training data.

s, mu, nu and w (smoothing, order weight, duration weight, burstiness) by the forced-choice accuracy at 25/50/75 %
and at the end + TP - 0.25 EDT on validation folds held out of the training sequences (nested
cross-validation, calibration.validation_folds), the threshold on the same held-out sequences for at
most 5 % false positives (calibration.choose_threshold, on the log-odds scale). Ties go to the
simpler candidate: mu = nu = w = 0 (naive Bayes over the onsets) first, the strongest smoothing first.
"""
import itertools
import time

import numpy as np

from .calibration import EDT_COST, choose_threshold, threshold_figures, validation_folds, validation_labels
from .confidence import LOG_ODDS
from .evidence import EvidenceModel, build_graphs, observe
from .metrics import ACCURACY_FRACTIONS

SMOOTHINGS = (1.0, 0.3, 0.1)  # candidates of s, the simplest (strongest smoothing) first
ORDER_WEIGHTS = (0.0, 0.25, 0.5, 0.75)  # candidates of mu, naive Bayes first
DURATION_WEIGHTS = (0.0, 0.03, 0.3)  # candidates of nu (value per active second against per onset), none first
#: candidates of w, the multinomial first; 1 / w is how many onsets of a performance weigh as much as the
#: action's pooled distribution when its repeats are predicted (about 33, 10, 3)
BURSTINESS = (0.0, 0.03, 0.1, 0.3)
ACCURACY_KEYS = tuple("accuracy_at_%d" % round(100 * f) for f in ACCURACY_FRACTIONS) + ("accuracy_at_end",)


def _validation_runs(train_seqs, dt, group, validation):
    """[(graphs, [(observed, duration)], labels)] per validation fold, the counts built once."""
    runs = []
    for training, held_out in validation_folds(train_seqs, group, validation):
        actions = sorted({s.action for s in training})
        kept, labels = validation_labels(training, held_out, actions)
        runs.append((build_graphs(training, dt, actions),
                     [(observe(s, dt), s.duration) for s in kept],
                     labels))
    return runs


def _candidate(runs, dt, smoothing, order_weight, duration_weight, burstiness):
    """The validation figures of one choice of s, mu, nu, w, with its calibrated threshold."""
    posteriors, labels, durations = [], [], []
    for graphs, sequences, fold_labels in runs:
        model = EvidenceModel(graphs, smoothing, order_weight, duration_weight, burstiness=burstiness)
        posteriors += [model.posteriors(observed, dt) for observed, _ in sequences]
        durations += [duration for _, duration in sequences]
        labels += fold_labels
    out = {"smoothing": smoothing, "order_weight": order_weight, "duration_weight": duration_weight,
           "burstiness": burstiness, "threshold": choose_threshold(posteriors, labels, durations, dt, LOG_ODDS),
           "objective": 0.0}
    if labels:  # else nothing to validate on: the first (simplest) candidate, the most cautious threshold
        m = threshold_figures(posteriors, labels, durations, dt, out["threshold"], LOG_ODDS)
        out.update({k: m[k] for k in ACCURACY_KEYS + ("true_positive_rate", "false_positive_rate", "mean_edt")})
        out["objective"] = float(np.mean([m[k] for k in ACCURACY_KEYS]) + m["true_positive_rate"]
                                 - EDT_COST * (m["mean_edt"] if m["mean_edt"] is not None else 1.0))
    return out


def fit(train_seqs, dt, group=None, validation=None, objects=None):
    """The evidence model of ``train_seqs`` with s, mu, nu, w and the threshold chosen on held-out
    training sequences (``validation`` if given, else calibration.inner_folds with ``group``);
    returns (model, selection) with the validation figures of every candidate."""
    started = time.process_time()
    runs = _validation_runs(train_seqs, dt, group, validation)
    candidates = [_candidate(runs, dt, s, mu, nu, w)
                  for nu, w, mu, s in itertools.product(DURATION_WEIGHTS, BURSTINESS, ORDER_WEIGHTS, SMOOTHINGS)]
    best = candidates[0]
    for c in candidates[1:]:  # a later (less smoothed, more ordered, burstier, more timed) one must do strictly better
        if c["objective"] > best["objective"] + 1e-12:
            best = c
    model = EvidenceModel(build_graphs(train_seqs, dt), best["smoothing"], best["order_weight"],
                          best["duration_weight"], best["threshold"], objects, best["burstiness"])
    selection = {"chosen": best, "candidates": candidates, "n_validation": sum(len(r[2]) for r in runs),
                 "n_folds": len(runs), "training_cpu_s": time.process_time() - started}
    return model, selection
