"""Evaluation protocols behind ``a2sn evaluate`` (thesis §15.2 and real recordings).

Every protocol returns a JSON-ready dict with at least n_tests, true_positive_rate,
false_positive_rate, undetected_rate, mean_edt, mean_cod, alpha, beta (metrics.evaluate).
"""
import os
import re
from dataclasses import dataclass, replace

import numpy as np

from .baseline import NaiveBayes
from .decision import decide_trace
from .early_baseline import NAME as EARLY_NAME, EarlyNaiveBayes
from .engine import Pool, matching_to_dict
from .errors import A2SNError
from .event_noise import NoiseSettings
from .metrics import evaluate_runs
from .sequences import (generate_sequences, generate_tests, group_by_action, load_labelled_sequences,
                        load_master_sequences)
from .settings import THESIS_ALPHA, THESIS_BETA
from .simulation import run_sequences
from .training import build_graphs, train

#: Thesis Table 15.1 (alpha = 5, beta = 10, 5 training sequences per action, 1,000 tests).
THESIS_TABLE_15_1 = {"undetected_rate": 0.002, "true_positive_rate": 0.836, "false_positive_rate": 0.162,
                     "mean_edt": 0.188, "mean_cod": 6.85}


def perceived_training(train_by_action, objects, settings, rng):
    """The training sequences plus, with ``settings.train_confusion``, ``train_copies`` copies
    of each as the perception would report them (its confusion matrix applied, from ``rng``):
    the graphs then hold the states a confused perception passes through, and the edge
    weights (event specificity) are those of the perceived events."""
    if not settings.train_confusion:
        return train_by_action
    noise = NoiseSettings(confusion_path=settings.train_confusion).build(objects, _all(train_by_action))
    return {action: seqs + [noise.apply(s, rng) for s in seqs for _ in range(settings.train_copies)]
            for action, seqs in train_by_action.items()}


def fit(train_by_action, objects, settings, validation=None, progress=None, rng=None):
    """Graphs (weights set) and decision parameters: trained, or the fixed alpha and beta.
    ``rng`` draws the perceived training copies of ``settings.train_confusion``."""
    if settings.train_confusion and settings.train_params and validation is None:
        # Leave-one-out would hold a sequence out but keep its perceived copies in the graphs.
        raise A2SNError("--train-confusion with --train-params needs generated validation sequences "
                        "(--master-sequences)")
    train_by_action = perceived_training(train_by_action, objects, settings, rng)
    if settings.train_params:
        params = train(train_by_action, objects, settings.decay, settings.dt, validation, progress=progress,
                       matching=settings.matching, event_weights=settings.event_weights,
                       false_positive_cost=settings.false_positive_cost)
    else:
        params = {"alpha": settings.alpha, "beta": settings.beta, "gamma": settings.gamma}
    return build_graphs(train_by_action, objects, params["gamma"], settings.event_weights), params


def run_a2sn(graphs, tests, alpha, beta, settings, progress=None):
    """(traces, decisions) of the test sequences."""
    traces = run_sequences(Pool(graphs, settings.decay, matching=settings.matching), tests, settings.dt, progress)
    return traces, [decide_trace(t, alpha, beta) for t in traces]


def _labels(tests, actions):
    unknown = sorted({s.action for s in tests} - set(actions))
    if unknown:
        raise A2SNError("test sequences of action(s) without training sequences: %s" % ", ".join(unknown))
    return [actions.index(s.action) for s in tests], [s.duration for s in tests]


def _score(traces, decisions, tests, actions, settings):
    labels, durations = _labels(tests, actions)
    return evaluate_runs(traces, decisions, labels, durations, settings.dt, actions)


def training_perception(settings):
    """How the graphs were weighted and saw the perception, for the JSON and decision.yaml
    (information only: the graphs already hold it)."""
    perception = {"event_weights": settings.event_weights}
    if settings.train_confusion:
        # the file name only: the information does not depend on where the tool was run
        perception.update(train_confusion=os.path.basename(settings.train_confusion),
                          train_copies=settings.train_copies)
    return perception


def _parameters(params, settings):
    out = dict({"alpha": params["alpha"], "beta": params["beta"], "gamma": params["gamma"],
                "decay": settings.decay, "rate_hz": settings.rate_hz, "trained": settings.train_params,
                "matching": matching_to_dict(settings.matching)}, **training_perception(settings))
    if settings.train_params:
        out["training"] = dict({k: params[k] for k in ("objective", "n_validation", "validation_source", "validation")},
                               false_positive_cost=settings.false_positive_cost)
    return out


def _all(train_by_action):
    return [s for seqs in train_by_action.values() for s in seqs]


@dataclass
class MasterRun:
    """Graphs of the thesis protocol and the random streams the rest of the run draws from."""
    objects: object
    generators: dict
    train_by_action: dict
    graphs: list
    params: dict
    test_rng: np.random.Generator
    stream_rng: np.random.Generator
    noise_rng: np.random.Generator


def master_graphs(path, n_train, seed, settings, n_validation=100, hold_present=True, progress=None,
                  validation_noise=None):
    """Graphs from ``n_train`` generated sequences per action, parameters trained if asked.

    Training, test, validation, stream sequences, the test noise, the validation noise and
    the perceived training copies come from seven independent random streams of ``seed``
    (numpy SeedSequence.spawn; the first six as before the seventh was added):
    training never sees a test sequence. ``validation_noise`` (a NoiseSettings) makes the
    validation sequences noisy, so that alpha, beta and gamma are chosen for that perception;
    without it ``settings.train_confusion`` is that perception (the validation sequences are
    perceived as the graphs' training copies are).
    """
    if n_train < 1 or (settings.train_params and n_validation < 1):
        raise A2SNError("--train and --validation must be >= 1")
    objects, generators = load_master_sequences(path)
    train_rng, test_rng, validation_rng, stream_rng, noise_rng, validation_noise_rng, perception_rng = (
        np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(7))
    train_by_action = generate_sequences(generators, n_train, train_rng, hold_present)
    validation = None
    if validation_noise is None and settings.train_confusion:
        validation_noise = NoiseSettings(confusion_path=settings.train_confusion)
    if settings.train_params:
        validation = _all(generate_sequences(generators, n_validation, validation_rng, hold_present))
        if validation_noise is not None:
            noise = validation_noise.build(objects, _all(train_by_action))
            validation = noise.apply_all(validation, validation_noise_rng)
    graphs, params = fit(train_by_action, objects, settings, validation, progress, perception_rng)
    return MasterRun(objects, generators, train_by_action, graphs, params, test_rng, stream_rng, noise_rng)


def master_protocol(path, n_train, n_tests, seed, settings, n_validation=100, hold_present=True,
                    progress=None, noise=None, noisy_validation=False):
    """Thesis §15.2: graphs from ``n_train`` sequences per action, ``n_tests`` random tests
    (with ``noise``, a NoiseSettings, applied to the tests and, with ``noisy_validation``,
    to the validation sequences of --train-params; never to the training sequences).

    With ``train_params`` the result also holds the figures of the thesis's formalism, exact
    states, alpha = 5, beta = 10 and uniform weights, on the same tests (``thesis_parameters``).
    """
    if n_tests < 1:
        raise A2SNError("--tests must be >= 1")
    noise = noise or NoiseSettings()
    if noisy_validation and not settings.train_params:
        raise A2SNError("--noisy-validation needs --train-params")
    run = master_graphs(path, n_train, seed, settings, n_validation, hold_present, progress,
                        noise if noisy_validation else None)
    tests = generate_tests(run.generators, n_tests, run.test_rng, hold_present)
    tests = noise.build(run.objects, _all(run.train_by_action)).apply_all(tests, run.noise_rng)
    actions = [g.action for g in run.graphs]
    traces, decisions = run_a2sn(run.graphs, tests, run.params["alpha"], run.params["beta"], settings, progress)
    result = _score(traces, decisions, tests, actions, settings)
    result.update(_parameters(run.params, settings))
    result.update(protocol="master-sequences", seed=seed, n_train=n_train, hold_present=hold_present,
                  graph_nodes={g.action: g.n_nodes for g in run.graphs}, noise=noise.describe(),
                  noisy_validation=noisy_validation)
    if settings.train_params:
        plain = build_graphs(run.train_by_action, run.objects, 0.0)
        exact = replace(settings, matching=None)
        traces, decisions = run_a2sn(plain, tests, THESIS_ALPHA, THESIS_BETA, exact)
        result["thesis_parameters"] = dict(_score(traces, decisions, tests, actions, settings),
                                           alpha=THESIS_ALPHA, beta=THESIS_BETA, gamma=0.0)
    return result


def _recordings(train_seqs, tests, objects, settings, noise, rng, progress=None, group=None):
    """A2SN (leave-one-out training if asked), the naive Bayes baseline and the early one
    (its validation folds by ``group``, see calibration.inner_folds) on the same tests, made
    noisy first; returns the runs, the actions, the parameters and the noisy tests."""
    train_by_action = group_by_action(train_seqs)
    tests = noise.build(objects, train_seqs).apply_all(tests, rng)
    graphs, params = fit(train_by_action, objects, settings, None, progress, rng)
    actions = [g.action for g in graphs]
    traces, decisions = run_a2sn(graphs, tests, params["alpha"], params["beta"], settings)
    bayes = NaiveBayes(train_by_action)
    runs = [bayes.run(s, settings.dt) for s in tests]
    early = EarlyNaiveBayes(train_seqs, settings.dt, group)
    early_runs = [early.run(s, settings.dt) for s in tests]
    return ((traces, decisions, [p for p, _ in runs], [d for _, d in runs], [p for p, _ in early_runs],
             [d for _, d in early_runs]), actions, params, tests)


def csv_protocol(train_csv, test_csv, settings, progress=None, noise=None, seed=0):
    """Graphs from one labelled CSV, tested on another; naive Bayes baseline beside."""
    noise = noise or NoiseSettings()
    objects, (train_seqs, tests) = load_labelled_sequences(train_csv, test_csv)
    (traces, decisions, posteriors, nb_decisions, early_posteriors, early_decisions), actions, params, tests = \
        _recordings(train_seqs, tests, objects, settings, noise, np.random.default_rng(seed), progress)
    result = _score(traces, decisions, tests, actions, settings)
    result.update(_parameters(params, settings))
    result["baseline"] = dict(_score(posteriors, nb_decisions, tests, actions, settings), name="naive Bayes")
    result["early_baseline"] = dict(_score(early_posteriors, early_decisions, tests, actions, settings),
                                    name=EARLY_NAME)
    result.update(protocol="train/test CSV", noise=noise.describe(), seed=seed)
    return result


def group_of(sequence, rule):
    """The group of a sequence: a CSV column's value, or ``regex:PATTERN`` on its name
    (first capture group if any, else the whole match)."""
    if rule.startswith("regex:"):
        try:
            match = re.search(rule[len("regex:"):], sequence.name)
        except re.error as e:
            raise A2SNError("bad group rule %r: %s" % (rule, e)) from None
        if not match:
            raise A2SNError("sequence %s does not match %s" % (sequence.name, rule))
        return match.group(1) if match.groups() else match.group(0)
    if rule not in sequence.attributes:
        raise A2SNError("no column %r for leave-one-group-out (columns: %s)"
                        % (rule, ", ".join(sorted(sequence.attributes)) or "none beyond the six required"))
    return sequence.attributes[rule]


def group_folds(sequences, rule, progress=None):
    """Leave-one-group-out folds of ``sequences``: (group, held-out, training sequences) for
    each group in turn; A2SNError for fewer than 2 groups or a fold missing an action."""
    groups = sorted({group_of(s, rule) for s in sequences})
    if len(groups) < 2:
        raise A2SNError("leave-one-group-out needs at least 2 groups, found %d" % len(groups))
    all_actions = {s.action for s in sequences}
    for group in progress(groups) if progress else groups:
        held_out = [s for s in sequences if group_of(s, rule) == group]
        train_seqs = [s for s in sequences if group_of(s, rule) != group]
        missing = sorted(all_actions - {s.action for s in train_seqs})
        if missing:
            raise A2SNError("without group %s no sequence of %s is left for training" % (group, ", ".join(missing)))
        yield group, held_out, train_seqs


def logo_protocol(csv_path, rule, settings, progress=None, noise=None, seed=0):
    """Leave-one-group-out over one labelled CSV: each group in turn is the test set."""
    noise = noise or NoiseSettings()
    rng = np.random.default_rng(seed)
    objects, (sequences,) = load_labelled_sequences(csv_path)
    all_actions = sorted({s.action for s in sequences})
    tests, runs, folds = [], [], []
    for group, held_out, train_seqs in group_folds(sequences, rule, progress):
        fold_runs, actions, params, held_out = _recordings(train_seqs, held_out, objects, settings, noise, rng,
                                                           group=lambda s: group_of(s, rule))
        tests += held_out
        runs.append(fold_runs)
        folds.append({"group": group, "n_tests": len(held_out), "alpha": params["alpha"],
                      "beta": params["beta"], "gamma": params["gamma"]})
    traces, decisions, posteriors, nb_decisions, early_posteriors, early_decisions = (
        [x for run in runs for x in run[i]] for i in range(6))
    result = _score(traces, decisions, tests, all_actions, settings)
    # Trained parameters differ per fold ("folds"); the top-level values are their medians.
    result.update({k: float(np.median([f[k] for f in folds])) for k in ("alpha", "beta", "gamma")},
                  decay=settings.decay, rate_hz=settings.rate_hz, trained=settings.train_params,
                  matching=matching_to_dict(settings.matching), **training_perception(settings))
    result["baseline"] = dict(_score(posteriors, nb_decisions, tests, all_actions, settings), name="naive Bayes")
    result["early_baseline"] = dict(_score(early_posteriors, early_decisions, tests, all_actions, settings),
                                    name=EARLY_NAME)
    result.update(protocol="leave-one-group-out", group_rule=rule, folds=folds, noise=noise.describe(), seed=seed)
    return result
