"""Training of the evidence recogniser (evidence.py): every number chosen on held-out training data.

s, mu, nu, w and pooled kinds (smoothing, order weight, duration weight, burstiness, whether the share of
present and moving onsets is all actions' or each action's own) by the forced-choice accuracy at 25/50/75 %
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
#: candidates of pooled kinds (evidence.EvidenceModel._smoothed), each action's own share of present and moving
#: onsets first
POOLED_KINDS = (False, True)
ACCURACY_KEYS = tuple("accuracy_at_%d" % round(100 * f) for f in ACCURACY_FRACTIONS) + ("accuracy_at_end",)


def pooled_kinds_of(generated, recorded):
    """fit's ``pooled_kinds`` for training sequences generated from master sequences and/or recorded:
    generated ones have every event of their master sequences, so each action's own share of
    present and moving onsets is exact (False); recorded ones have the kinds their observation let
    through, which may or may not tell the actions apart (None: chosen on the validation folds);
    both together compare shares observed differently, which validation folds of the same sources
    cannot show (True)."""
    if generated and recorded:
        return True
    return False if generated else None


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


def _candidate(runs, dt, smoothing, order_weight, duration_weight, burstiness, pooled_kinds):
    """The validation figures of one choice of s, mu, nu, w and pooled kinds, with its calibrated threshold."""
    posteriors, labels, durations = [], [], []
    for graphs, sequences, fold_labels in runs:
        model = EvidenceModel(graphs, smoothing, order_weight, duration_weight, burstiness=burstiness,
                              pooled_kinds=pooled_kinds)
        posteriors += [model.posteriors(observed, dt) for observed, _ in sequences]
        durations += [duration for _, duration in sequences]
        labels += fold_labels
    out = {"smoothing": smoothing, "order_weight": order_weight, "duration_weight": duration_weight,
           "burstiness": burstiness, "pooled_kinds": pooled_kinds,
           "threshold": choose_threshold(posteriors, labels, durations, dt, LOG_ODDS),
           "objective": 0.0}
    if labels:  # else nothing to validate on: the first (simplest) candidate, the most cautious threshold
        m = threshold_figures(posteriors, labels, durations, dt, out["threshold"], LOG_ODDS)
        out.update({k: m[k] for k in ACCURACY_KEYS + ("true_positive_rate", "false_positive_rate", "mean_edt")})
        out["objective"] = float(np.mean([m[k] for k in ACCURACY_KEYS]) + m["true_positive_rate"]
                                 - EDT_COST * (m["mean_edt"] if m["mean_edt"] is not None else 1.0))
    return out


def fit(train_seqs, dt, group=None, validation=None, objects=None, pooled_kinds=None):
    """The evidence model of ``train_seqs`` with s, mu, nu, w, pooled kinds (unless ``pooled_kinds``
    fixes them) and the threshold chosen on held-out training sequences (``validation`` if given,
    else calibration.inner_folds with ``group``); returns (model, selection) with the validation
    figures of every candidate."""
    started = time.process_time()
    runs = _validation_runs(train_seqs, dt, group, validation)
    pooled = POOLED_KINDS if pooled_kinds is None else (pooled_kinds,)
    candidates = [_candidate(runs, dt, s, mu, nu, w, k)
                  for k, nu, w, mu, s in itertools.product(pooled, DURATION_WEIGHTS, BURSTINESS, ORDER_WEIGHTS,
                                                           SMOOTHINGS)]
    best = candidates[0]
    for c in candidates[1:]:  # a later (less smoothed, more ordered, burstier, more timed, pooled) one must be better
        if c["objective"] > best["objective"] + 1e-12:
            best = c
    model = EvidenceModel(build_graphs(train_seqs, dt), best["smoothing"], best["order_weight"],
                          best["duration_weight"], best["threshold"], objects, best["burstiness"],
                          best["pooled_kinds"])
    selection = {"chosen": best, "candidates": candidates, "n_validation": sum(len(r[2]) for r in runs),
                 "n_folds": len(runs), "training_cpu_s": time.process_time() - started}
    return model, selection
