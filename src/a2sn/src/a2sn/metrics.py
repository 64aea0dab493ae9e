"""Performance indicators of a recognition run (thesis §11.3, §12.4.1, Table 15.1).

Per test sequence, from its per-tick decisions (decision.decide_trace) and max values:
- outcome of the *first* decision: true positive, false positive, or undetected (none made);
- EDT (early detection time) = t* / T for true positives, t* = end of the first tick from
  which the correct action is recognised and no other action is recognised until the end
  of the sequence ("consistently detected"); T = the action runtime. A true positive that
  is later overturned for good counts EDT = 1 (detected only at the end);
- COD = maxNodeVal of the correct graph / maxNodeVal of the strongest other graph, at the
  first decision of true positives (the thesis reports it for correct detections only; it is
  +inf when every other graph is still at 0: those are counted, not averaged);
- ACOD = COD averaged over the ticks of the whole runtime where another graph is above 0;
- accuracy = forced choice at the end: the graph with the strictly highest maxNodeVal at the
  last tick is the correct one (used for real recordings, next to the baseline);
  ``accuracy_at_end`` is the same figure, ``accuracy_at_25/50/75`` the forced choice at the
  tick where 25/50/75 % of the sequence's ticks are done (tick ceil(f * ticks)).
"""
import numpy as np

from .decision import NONE

#: Fractions of each sequence after which the forced-choice accuracy is reported.
ACCURACY_FRACTIONS = (0.25, 0.5, 0.75)


def pad_traces(traces, fill=0.0):
    """List of (ticks_i, graphs) arrays -> (n, max ticks, graphs) array and the tick counts."""
    lengths = np.array([len(t) for t in traces])
    out = np.full((len(traces), lengths.max(), traces[0].shape[1]), fill)
    for i, t in enumerate(traces):
        out[i, :len(t)] = t
    return out, lengths


def evaluate(decisions, traces, lengths, labels, durations, dt, actions=None):
    """Aggregate indicators; arrays are padded: decisions (n, T) with NONE past each length,
    traces (n, T, graphs), labels (n,) graph indices, durations (n,) seconds."""
    labels = np.asarray(labels)
    n = len(labels)
    any_decision, first, tp, fp, edt = first_decisions(decisions, lengths, labels, durations, dt)
    valid = np.arange(np.shape(decisions)[1])[None, :] < np.asarray(lengths)[:, None]

    own = np.take_along_axis(traces, labels[:, None, None], axis=2)[..., 0]
    others = traces.copy()
    np.put_along_axis(others, labels[:, None, None], -np.inf, axis=2)
    other = others.max(axis=2) if traces.shape[2] > 1 else np.zeros_like(own)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # COD of posteriors near 0
        cod_all = np.where(other > 0, own / other, np.inf)
    cod_first = cod_all[np.arange(n), np.maximum(first, 0)]
    cod_tp = cod_first[tp]
    acod_ticks = valid & (other > 0)
    with np.errstate(invalid="ignore", over="ignore"):
        acod = np.where(acod_ticks, cod_all, 0.0).sum(axis=1) / acod_ticks.sum(axis=1)

    lengths = np.asarray(lengths)
    accuracy = {"accuracy_at_%d" % round(100 * f): _forced_choice(traces, np.ceil(f * lengths - 1e-9) - 1, labels)
                for f in ACCURACY_FRACTIONS}
    accuracy["accuracy_at_end"] = _forced_choice(traces, lengths - 1, labels)

    result = {
        "n_tests": int(n),
        "true_positive_rate": float(tp.mean()),
        "false_positive_rate": float(fp.mean()),
        "undetected_rate": float((~any_decision).mean()),
        "mean_edt": float(edt[tp].mean()) if tp.any() else None,
        "mean_cod": float(cod_tp[np.isfinite(cod_tp)].mean()) if np.isfinite(cod_tp).any() else None,
        "n_cod_infinite": int((~np.isfinite(cod_tp)).sum()),
        "mean_acod": float(np.nanmean(acod)) if np.isfinite(acod).any() else None,
        "accuracy": accuracy["accuracy_at_end"],
    }
    result.update(accuracy)
    if actions is not None:
        result["per_action"] = {
            a: {"n_tests": int((labels == i).sum()),
                "true_positive_rate": float(tp[labels == i].mean()) if (labels == i).any() else None}
            for i, a in enumerate(actions)}
    return result


def first_decisions(decisions, lengths, labels, durations, dt):
    """Per sequence of padded (n, T) ``decisions``: any decision, the first decision's tick,
    true positive, false positive, EDT (1 where there is no consistent correct decision)."""
    decisions = np.asarray(decisions)
    labels = np.asarray(labels)
    n, n_ticks = decisions.shape
    ticks = np.arange(n_ticks)
    valid = ticks[None, :] < np.asarray(lengths)[:, None]
    decided = (decisions != NONE) & valid
    any_decision = decided.any(axis=1)
    first = np.where(any_decision, decided.argmax(axis=1), -1)
    first_label = np.where(any_decision, decisions[np.arange(n), np.maximum(first, 0)], NONE)
    tp = any_decision & (first_label == labels)
    fp = any_decision & (first_label != labels)
    wrong = decided & (decisions != labels[:, None])
    last_wrong = np.where(wrong.any(axis=1), n_ticks - 1 - wrong[:, ::-1].argmax(axis=1), -1)
    correct_after = (decisions == labels[:, None]) & valid & (ticks[None, :] > last_wrong[:, None])
    has_star = correct_after.any(axis=1)
    t_star = (correct_after.argmax(axis=1) + 1) * dt
    edt = np.where(has_star, np.minimum(t_star / np.asarray(durations, dtype=float), 1.0), 1.0)
    return any_decision, first, tp, fp, edt


def _forced_choice(traces, ticks, labels):
    """Fraction of sequences whose strictly highest graph at tick ``ticks[i]`` is the label."""
    ticks = np.maximum(np.asarray(ticks, dtype=int), 0)
    values = traces[np.arange(len(traces)), ticks]
    order = np.sort(values, axis=1)
    strict = order[:, -1] > (order[:, -2] if traces.shape[2] > 1 else 0.0)
    return float((strict & (values.argmax(axis=1) == labels)).mean())


def evaluate_runs(traces, decisions, labels, durations, dt, actions=None):
    """evaluate() for lists of per-sequence (ticks, graphs) traces and (ticks,) decisions."""
    padded, lengths = pad_traces(traces)
    padded_decisions = np.full(padded.shape[:2], NONE)
    for i, d in enumerate(decisions):
        padded_decisions[i, :len(d)] = d
    return evaluate(padded_decisions, padded, lengths, np.asarray(labels), np.asarray(durations), dt, actions)
