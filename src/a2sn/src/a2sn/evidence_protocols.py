"""``a2sn evaluate`` with the evidence recogniser (evidence.py), the default.

The protocols of experiments.py (leave-one-group-out over a labelled CSV, train/test CSVs,
the thesis's generated sequences) run the evidence recogniser, trained inside each fold
(its own validation folds held out of the fold's training sequences), and beside it on the
same tests the naive Bayes baseline (forced choice) and the early naive Bayes baseline
(early_baseline.py, its threshold chosen on the same training sequences). The result dicts
have the keys of experiments.py's, plus ``early_baseline`` and ``selection`` (what each
fold's training chose, and its CPU time).
"""
import numpy as np

from . import early_baseline, evidence_training
from .baseline import NaiveBayes
from .errors import A2SNError
from .experiments import group_folds, group_of
from .metrics import evaluate_runs
from .sequences import generate_sequences, generate_tests, group_by_action, load_labelled_sequences, \
    load_master_sequences

RECOGNISER = "evidence"


def _runs(model, tests, dt):
    runs = [model.run(s, dt) for s in tests]
    return [p for p, _ in runs], [d for _, d in runs]


def _fold(train_seqs, tests, dt, group=None, validation=None, objects=None, generated=False):
    """The three recognisers trained on ``train_seqs`` (``generated`` from master sequences, else
    recorded) and run on ``tests``: {name: (posteriors, decisions)}, the evidence model's selection,
    the actions."""
    model, selection = evidence_training.fit(train_seqs, dt, group, validation, objects,
                                             evidence_training.pooled_kinds_of(generated, not generated))
    early = early_baseline.EarlyNaiveBayes(train_seqs, dt, group, validation)
    bayes = NaiveBayes(group_by_action(train_seqs))
    unknown = sorted({s.action for s in tests} - set(model.actions))
    if unknown:
        raise A2SNError("test sequences of action(s) without training sequences: %s" % ", ".join(unknown))
    runs = {"a2sn": _runs(model, tests, dt), "early": _runs(early, tests, dt), "baseline": _runs(bayes, tests, dt)}
    selection = dict(selection["chosen"], n_validation=selection["n_validation"], n_folds=selection["n_folds"],
                     training_cpu_s=selection["training_cpu_s"], early_threshold=early.threshold)
    return runs, selection, model


def _score(runs, tests, actions, dt):
    labels = [actions.index(s.action) for s in tests]
    durations = [s.duration for s in tests]
    result = evaluate_runs(*runs["a2sn"], labels, durations, dt, actions)
    result["baseline"] = dict(evaluate_runs(*runs["baseline"], labels, durations, dt, actions), name="naive Bayes")
    result["early_baseline"] = dict(evaluate_runs(*runs["early"], labels, durations, dt, actions),
                                    name=early_baseline.NAME)
    return result


def _merge(fold_runs):
    return {k: tuple([x for runs in fold_runs for x in runs[k][i]] for i in range(2)) for k in fold_runs[0]}


def logo_protocol(csv_path, rule, rate_hz):
    """Leave-one-group-out; inside each fold the recogniser's own folds leave one of the
    remaining groups out."""
    dt = 1.0 / rate_hz
    objects, (sequences,) = load_labelled_sequences(csv_path)
    actions = sorted({s.action for s in sequences})
    tests, fold_runs, folds = [], [], []
    for group, held_out, train_seqs in group_folds(sequences, rule):
        runs, selection, _ = _fold(train_seqs, held_out, dt, lambda s: group_of(s, rule))
        tests += held_out
        fold_runs.append(runs)
        folds.append(dict(selection, group=group, n_tests=len(held_out)))
    result = _score(_merge(fold_runs), tests, actions, dt)
    result.update(protocol="leave-one-group-out", group_rule=rule, recogniser=RECOGNISER, rate_hz=rate_hz,
                  folds=folds, max_training_cpu_s=max(f["training_cpu_s"] for f in folds))
    return result


def csv_protocol(train_csv, test_csv, rate_hz):
    """Trained on one labelled CSV (its own validation folds: stratified), tested on another."""
    dt = 1.0 / rate_hz
    objects, (train_seqs, tests) = load_labelled_sequences(train_csv, test_csv)
    runs, selection, model = _fold(train_seqs, tests, dt)
    result = _score(runs, tests, model.actions, dt)
    result.update(protocol="train/test CSV", recogniser=RECOGNISER, rate_hz=rate_hz, selection=selection,
                  max_training_cpu_s=selection["training_cpu_s"])
    return result


def master_model(path, n_train, seed, n_validation=100, hold_present=True):
    """Thesis protocol: the model of ``n_train`` generated sequences per action, chosen on
    ``n_validation`` generated validation sequences per action (random streams of ``seed``
    as experiments.master_graphs draws them: training, tests, validation)."""
    if n_train < 1 or n_validation < 1:
        raise A2SNError("--train and --validation must be >= 1")
    objects, generators = load_master_sequences(path)
    train_rng, test_rng, validation_rng = (np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(7)[:3])
    train_seqs = [s for seqs in generate_sequences(generators, n_train, train_rng, hold_present).values() for s in seqs]
    validation = [s for seqs in generate_sequences(generators, n_validation, validation_rng, hold_present).values()
                  for s in seqs]
    return objects, generators, train_seqs, validation, test_rng


def master_protocol(path, n_train, n_tests, seed, rate_hz, n_validation=100, hold_present=True):
    if n_tests < 1:
        raise A2SNError("--tests must be >= 1")
    dt = 1.0 / rate_hz
    objects, generators, train_seqs, validation, test_rng = master_model(path, n_train, seed, n_validation,
                                                                         hold_present)
    tests = generate_tests(generators, n_tests, test_rng, hold_present)
    runs, selection, model = _fold(train_seqs, tests, dt, validation=validation, objects=objects.names,
                                   generated=True)
    result = _score(runs, tests, model.actions, dt)
    result.update(protocol="master-sequences", recogniser=RECOGNISER, seed=seed, n_train=n_train,
                  hold_present=hold_present, rate_hz=rate_hz, selection=selection,
                  max_training_cpu_s=selection["training_cpu_s"])
    return result
