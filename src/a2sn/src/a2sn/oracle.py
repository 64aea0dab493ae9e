"""An upper bound for the thesis protocol under perception noise (``a2sn oracle``).

A Bayes oracle that knows what A2SN only learns from 5 training sequences: the master
sequences and the noise exactly. It sees, like the pool, which events become active and in
what order (an event already active, e.g. a second "mug present", is no new information),
but no timing. Its posterior of each action given the order so far is estimated by counting
the orders of many sequences generated and made noisy the same way as the tests (uniform
prior: the tests are balanced); it decides at the first event after which the posterior of
an action reaches a threshold. TP/FP/undetected per threshold and the forced choice at the
end bound what any recogniser of these events can do (up to the sampling error).
"""
from collections import Counter

import numpy as np

from .errors import A2SNError
from .sequences import load_master_sequences


def first_activation_order(sequence):
    """The events in the order they first became active."""
    order = []
    for event in sequence.onsets():
        if event not in order:
            order.append(event)
    return tuple(order)


class Oracle:
    """Posterior of the actions given a prefix of the first-activation order."""

    def __init__(self, generators, noise, n_samples, rng, progress=None):
        self.actions = sorted(generators)
        self._counts = Counter()
        for action in progress(self.actions) if progress else self.actions:
            for _ in range(n_samples):
                order = first_activation_order(noise.apply(generators[action].generate(rng), rng))
                for k in range(1, len(order) + 1):
                    self._counts[action, order[:k]] += 1

    def posterior(self, prefix):
        counts = np.array([self._counts[a, tuple(prefix)] for a in self.actions], dtype=float)
        total = counts.sum()
        return counts / total if total else np.full(len(self.actions), 1.0 / len(self.actions))

    def decide(self, order, threshold):
        """Index of the action decided at the first prefix reaching ``threshold``, or None."""
        for k in range(1, len(order) + 1):
            p = self.posterior(order[:k])
            if p.max() >= threshold:
                return int(p.argmax())
        return None


def oracle_protocol(path, noise_settings, n_samples, n_tests, seed, thresholds, progress=None):
    """Oracle figures on ``n_tests`` generated tests per action (a JSON-ready dict)."""
    if n_samples < 1 or n_tests < 1:
        raise A2SNError("--samples and --tests must be >= 1")
    if not thresholds or not all(0.0 < t <= 1.0 for t in thresholds):
        raise A2SNError("thresholds must be posteriors in (0, 1]")
    objects, generators = load_master_sequences(path)
    sample_rng, test_rng = (np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(2))
    known = [generators[a].generate(sample_rng) for a in sorted(generators)]  # objects for spurious events
    noise = noise_settings.build(objects, known)
    oracle = Oracle(generators, noise, n_samples, sample_rng, progress)
    tests = [(i, first_activation_order(noise.apply(generators[a].generate(test_rng), test_rng)))
             for i, a in enumerate(oracle.actions) for _ in range(n_tests)]
    end = np.mean([oracle.posterior(order).argmax() == label for label, order in tests])
    rows = []
    for threshold in thresholds:
        decisions = [(oracle.decide(order, threshold), label) for label, order in tests]
        rows.append({"threshold": float(threshold),
                     "true_positive_rate": float(np.mean([d == label for d, label in decisions])),
                     "false_positive_rate": float(np.mean([d is not None and d != label for d, label in decisions])),
                     "undetected_rate": float(np.mean([d is None for d, _ in decisions]))})
    return {"n_tests": len(tests), "n_samples_per_action": n_samples, "seed": seed,
            "noise": noise_settings.describe(), "accuracy_at_end": float(end), "thresholds": rows}
