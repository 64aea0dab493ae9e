"""The early-decision naive Bayes baseline (``a2sn evaluate``, ``a2sn classifiers``).

baseline.NaiveBayes over the onsets seen so far, deciding at the first tick where its
posterior reaches a threshold chosen on the training sequences alone
(calibration.choose_threshold over calibration.inner_folds: at most 5 % false positives on
held-out training sequences, the best TP - 0.25 EDT). It is the bar the evidence
recogniser's early decisions are measured against.
"""
from .baseline import NaiveBayes
from .calibration import choose_threshold, decisions_at, validation_folds, validation_labels
from .sequences import group_by_action

NAME = "early naive Bayes"


class EarlyNaiveBayes:
    def __init__(self, train_seqs, dt, group=None, validation=None):
        """``group`` (sequence -> group) or ``validation`` set the validation folds, see
        calibration.validation_folds."""
        posteriors, labels, durations = [], [], []
        for training, held_out in validation_folds(train_seqs, group, validation):
            bayes = NaiveBayes(group_by_action(training))
            kept, fold_labels = validation_labels(training, held_out, bayes.actions)
            posteriors += [bayes.run(s, dt)[0] for s in kept]
            labels += fold_labels
            durations += [s.duration for s in kept]
        self.threshold = choose_threshold(posteriors, labels, durations, dt)
        self.bayes = NaiveBayes(group_by_action(train_seqs))
        self.actions = self.bayes.actions

    def run(self, sequence, dt):
        """(posteriors (ticks, actions), decisions (ticks,)) over ``sequence``."""
        posteriors, _ = self.bayes.run(sequence, dt)
        return posteriors, decisions_at(posteriors, self.threshold)
