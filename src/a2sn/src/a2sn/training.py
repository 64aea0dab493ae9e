"""Training A2SN (thesis §12.4, left as future work there): edge weights, alpha and beta.

Learned parameters
- Edge weights (internal). An edge triggered by event e in the graph of action g gets
  ``weight = (K * P(g | e)) ** gamma``, K the number of actions and
  ``P(g | e) = f_g(e) / sum_h f_h(e)``, where f_g(e) is the fraction of g's training
  sequences in which e occurs. An event all actions share keeps weight 1, an event only g
  has gets K ** gamma: activation then flows faster through the events that tell actions
  apart. ``gamma = 0`` is the thesis's uniform weight 1.
  With ``event_weights="likelihood"`` the base K * P(g | e) becomes
  ``1 + max(0, log P(e | g) - mean over the other actions h of log P(e | h))``, P(e | g)
  the naive Bayes baseline's multinomial onset probabilities (counts, Laplace smoothing):
  an event that recurs in g's recordings but is rare elsewhere weighs more, as in naive
  Bayes; an event no more likely in g than elsewhere keeps 1.
- alpha, beta of the decision function (external).

Objective (the thesis's three objectives, §12.4.1, in one number), maximised over a grid
of gamma x alpha x beta on validation traces:

    J = TP - c * FP - 0.25 * EDT + 0.01 * ln(min(COD, 100))

TP, FP: true/false positive rates of the first decision; EDT: mean early detection time of
the true positives (0..1); COD: median confidence of detection of the true positives. With
the default c = 1 a wrong decision costs twice an undetected sequence (TP = 1 - FP -
undetected); c = 0.5 (1.5 times) suits a target that accepts some false positives, such as
TP >= 90 % with FP <= 10 %. 1 point of TP is worth 4 points of EDT, COD only breaks near-ties.

Validation traces never come from the test sequences: either sequences generated from
the master sequences with their own random stream, or, for recordings, leave-one-out over
the training sequences (each one run through graphs built without it).
"""
from collections import Counter

import numpy as np

from .baseline import NaiveBayes
from .decision import NONE, best_and_relative
from .engine import Pool
from .errors import A2SNError
from .graph import A2SNGraph
from .metrics import evaluate, pad_traces
from .settings import FALSE_POSITIVE_COST
from .simulation import run_sequences

GAMMAS = (0.0, 1.0, 2.0, 3.0, 4.0, 6.0)
ALPHAS = (0.0, 0.1, 0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 5.0, 8.0, 12.0, 20.0, 35.0, 60.0, 100.0)
N_BETAS = 40
EDT_WEIGHT = 0.25
COD_WEIGHT = 0.01


def event_specificity(train_by_action):
    """{action: {event: P(action | event)}} from the training sequences (module docstring)."""
    freq = {a: Counter(e for seq in seqs for e in set(seq.onsets())) for a, seqs in train_by_action.items()}
    freq = {a: {e: c / len(train_by_action[a]) for e, c in counts.items()} for a, counts in freq.items()}
    total = Counter()
    for counts in freq.values():
        total.update(counts)
    return {a: {e: f / total[e] for e, f in counts.items()} for a, counts in freq.items()}


def likelihood_bases(train_by_action):
    """{action: {event: 1 + max(0, log-likelihood ratio)}} (module docstring, "likelihood")."""
    bayes = NaiveBayes(train_by_action)
    events = {e for seqs in train_by_action.values() for s in seqs for e in s.onsets()}
    bases = {a: {} for a in bayes.actions}
    for e in events:
        log_p = bayes.log_likelihood(e)
        for i, action in enumerate(bayes.actions):
            others = np.delete(log_p, i)
            ratio = log_p[i] - others.mean() if others.size else 0.0
            bases[action][e] = 1.0 + max(0.0, float(ratio))
    return bases


def specificity_bases(train_by_action):
    """{action: {event: K * P(action | event)}} (module docstring)."""
    k = len(train_by_action)
    return {a: {e: k * p for e, p in spec.items()} for a, spec in event_specificity(train_by_action).items()}


EVENT_WEIGHTS = {"specificity": specificity_bases, "likelihood": likelihood_bases}


def set_edge_weights(graphs, bases, gamma):
    """Every edge weight of ``graphs``: the base of its trigger in its action, ** gamma."""
    for g in graphs:
        base = bases.get(g.action, {})
        for _, _, data in g.graph.edges(data=True):
            data["weight"] = float(base.get(data["trigger"], 1.0) ** gamma)


def build_graphs(train_by_action, objects, gamma=0.0, event_weights="specificity"):
    """One ended graph per action, merged from its training sequences, weights for ``gamma``
    from the ``event_weights`` rule (a key of EVENT_WEIGHTS)."""
    graphs = [A2SNGraph.from_sequences(seqs, action, objects.names)
              for action, seqs in sorted(train_by_action.items())]
    if gamma:
        set_edge_weights(graphs, EVENT_WEIGHTS[event_weights](train_by_action), gamma)
    return graphs


def objective(metrics, cod_median, false_positive_cost=FALSE_POSITIVE_COST):
    edt = metrics["mean_edt"] if metrics["mean_edt"] is not None else 1.0
    cod = min(cod_median, 100.0) if np.isfinite(cod_median) else 100.0
    return (metrics["true_positive_rate"] - false_positive_cost * metrics["false_positive_rate"] - EDT_WEIGHT * edt
            + COD_WEIGHT * np.log(max(cod, 1e-9)))


def search_decision(traces, labels, durations, dt, alphas=ALPHAS, false_positive_cost=FALSE_POSITIVE_COST):
    """Grid search of (alpha, beta) maximising the objective on traces; returns a dict."""
    padded, lengths = pad_traces(traces)
    labels = np.asarray(labels)
    valid = np.arange(padded.shape[1])[None, :] < lengths[:, None]
    best, top, rv = best_and_relative(padded)
    positive = top[valid & (top > 0)]
    if positive.size == 0:
        raise A2SNError("no graph was ever activated by the validation sequences")
    betas = np.unique(np.geomspace(np.quantile(positive, 0.01), positive.max(), N_BETAS))
    result = None
    for alpha in alphas:
        dominant = valid & (rv > 0) & (rv >= alpha)
        for beta in betas:
            decisions = np.where(dominant & (top >= beta), best, NONE)
            metrics = evaluate(decisions, padded, lengths, labels, durations, dt)
            score = objective(metrics, _median_cod(decisions, padded, labels), false_positive_cost)
            if result is None or score > result["objective"] + 1e-12:
                result = {"alpha": float(alpha), "beta": float(beta), "objective": float(score),
                          "validation": metrics}
    return result


def _median_cod(decisions, traces, labels):
    """Median COD at the first decision of the true positives (inf counts as large)."""
    decided = decisions != NONE
    rows = np.flatnonzero(decided.any(axis=1))
    first = decided[rows].argmax(axis=1)
    tp = decisions[rows, first] == labels[rows]
    if not tp.any():
        return 0.0
    rows, first = rows[tp], first[tp]
    values = traces[rows, first]
    own = values[np.arange(len(rows)), labels[rows]]
    values[np.arange(len(rows)), labels[rows]] = -np.inf
    other = values.max(axis=1)
    with np.errstate(divide="ignore"):
        return float(np.median(np.where(other > 0, own / other, np.inf)))


def validation_traces(train_by_action, objects, gamma, decay, dt, validation=None, matching=None,
                      event_weights="specificity"):
    """Traces, labels (graph indices) and durations of the validation runs (module docstring)."""
    actions = sorted(train_by_action)
    if validation is not None:
        pool = Pool(build_graphs(train_by_action, objects, gamma, event_weights), decay, matching=matching)
        runs = [(pool, seq) for seq in validation]
    else:
        runs = []
        for action in actions:
            seqs = train_by_action[action]
            if len(seqs) < 2:
                continue
            for i, held_out in enumerate(seqs):
                reduced = dict(train_by_action, **{action: seqs[:i] + seqs[i + 1:]})
                graphs = build_graphs(reduced, objects, gamma, event_weights)
                runs.append((Pool(graphs, decay, matching=matching), held_out))
        if not runs:
            raise A2SNError("leave-one-out training needs at least 2 training sequences of an action")
    traces = [run_sequences(pool, [seq], dt)[0] for pool, seq in runs]
    labels = [actions.index(seq.action) for _, seq in runs]
    durations = [seq.duration for _, seq in runs]
    return traces, labels, durations


def train(train_by_action, objects, decay, dt, validation=None, gammas=GAMMAS, progress=None, matching=None,
          event_weights="specificity", false_positive_cost=FALSE_POSITIVE_COST):
    """Learn gamma (edge weights from the ``event_weights`` rule), alpha and beta maximising the
    objective with ``false_positive_cost`` (c); returns the best parameters found."""
    unknown = {seq.action for seq in validation or ()} - set(train_by_action)
    if unknown:
        raise A2SNError("validation sequences of untrained action(s): %s" % ", ".join(sorted(unknown)))
    best = None
    for gamma in progress(gammas) if progress else gammas:
        traces, labels, durations = validation_traces(train_by_action, objects, gamma, decay, dt, validation,
                                                      matching, event_weights)
        found = search_decision(traces, labels, durations, dt, false_positive_cost=false_positive_cost)
        if best is None or found["objective"] > best["objective"] + 1e-12:
            best = dict(found, gamma=float(gamma), n_validation=len(traces),
                        validation_source="generated" if validation is not None else "leave-one-out")
    return best
