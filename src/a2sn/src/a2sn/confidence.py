"""Confidence of a recogniser's posteriors, and the decision at a threshold (live and offline).

The highest posterior (POSTERIOR), or its log-odds against all other actions together
(LOG_ODDS: the same order, but with resolution where the posterior rounds to 1, as it does when
log-likelihood evidence piles up). calibration.py chooses the threshold on training data.
"""
from dataclasses import dataclass

import numpy as np

from .decision import NONE

MAX_FALSE_POSITIVES = 0.05  # the bound the thresholds are chosen for (calibration.py)


def highest_posterior(posteriors):
    return np.asarray(posteriors).max(axis=1)


def log_odds(posteriors):
    """log(best posterior / the others' together) per tick: the posterior's logit, computed from
    the others' sum so that it keeps its resolution where the posterior rounds to 1 (+inf
    where the others all round to 0)."""
    ordered = np.sort(np.asarray(posteriors), axis=1)
    with np.errstate(divide="ignore"):
        return np.log(ordered[:, -1]) - np.log(ordered[:, :-1].sum(axis=1))


@dataclass(frozen=True)
class ConfidenceScale:
    name: str
    measure: object  # (ticks, actions) posteriors -> (ticks,) confidence
    thresholds: tuple  # candidates, increasing


#: Above 0.5 only one action can pass; naive Bayes posteriors are overconfident, hence the nines.
POSTERIOR = ConfidenceScale("posterior", highest_posterior,
                            (0.5, 0.6, 0.7, 0.8, 0.9, 0.95) + tuple(1.0 - 10.0 ** -k for k in range(2, 13)))
#: Log-odds L: the best action's posterior is e^L times the others' together, 0.1 (posterior 0.52)
#: to 880, each about 1.4 times the last.
LOG_ODDS = ConfidenceScale("log-odds", log_odds, tuple(float("%.2g" % (0.1 * 1.4 ** k)) for k in range(28)))


def decisions_at(posteriors, threshold, scale=POSTERIOR):
    """(ticks,) decisions: the best action where the confidence reaches ``threshold``, else NONE."""
    posteriors = np.asarray(posteriors)
    return np.where(scale.measure(posteriors) >= threshold, posteriors.argmax(axis=1), NONE)
