"""The early naive Bayes baseline and the evidence recogniser through the `a2sn` tool."""
import json
import os

import numpy as np
import pytest

from conftest import PACKAGE
from test_cli import a2sn, check_error
from test_standard_classifiers import write_csv
from a2sn.baseline import NaiveBayes
from a2sn.calibration import choose_threshold, inner_folds
from a2sn.confidence import MAX_FALSE_POSITIVES
from a2sn.cli import main
from a2sn.decision import NONE
from a2sn.early_baseline import EarlyNaiveBayes
from a2sn.sequences import Sequence, group_by_action

KSCGR = os.path.join(PACKAGE, "data", "kscgr_sequences.csv")
BREAKFAST = os.path.join(PACKAGE, "data", "breakfast_sequences.csv")


def recordings(rng, n):
    """Two actions sharing most events; the first event is a coin flip between them."""
    out = []
    for i in range(n):
        for action, own in (("tea", 11), ("soup", 21)):
            first = own if rng.random() < 0.7 else 32 - own
            out.append(Sequence("%s%d" % (action, i), action, [(first, 0, 1), (41, 2, 3), (own, 4, 5), (51, 6, 7)],
                                {"person": "p%d" % (i % 3)}))
    return out


def test_the_early_baseline_waits_where_naive_bayes_decides_at_once(rng):
    train, test = recordings(rng, 12), recordings(rng, 12)
    early = EarlyNaiveBayes(train, 1.0, lambda s: s.attributes["person"])
    bayes = NaiveBayes(group_by_action(train))
    first = lambda d: int(np.flatnonzero(d != NONE)[0]) if (d != NONE).any() else None  # noqa: E731
    for s in test:
        _, nb = bayes.run(s, 1.0)
        posteriors, decisions = early.run(s, 1.0)
        assert first(nb) == 0
        assert first(decisions) is None or first(decisions) > 0  # one ambiguous event is not enough
        assert ((decisions == NONE) | (posteriors.max(axis=1) >= early.threshold)).all()


def test_the_chosen_threshold_keeps_false_positives_within_the_bound_on_held_out_sequences(rng):
    train = recordings(rng, 12)
    folds = inner_folds(train, lambda s: s.attributes["person"])
    assert len(folds) == 3 and all(not set(map(id, a)) & set(map(id, b)) for a, b in folds)
    posteriors, labels, durations = [], [], []
    for training, held_out in folds:
        bayes = NaiveBayes(group_by_action(training))
        posteriors += [bayes.run(s, 1.0)[0] for s in held_out]
        labels += [bayes.actions.index(s.action) for s in held_out]
        durations += [s.duration for s in held_out]
    threshold = choose_threshold(posteriors, labels, durations, 1.0)
    wrong = sum(1 for p, y in zip(posteriors, labels)
                if (p.max(axis=1) >= threshold).any() and p[np.argmax(p.max(axis=1) >= threshold)].argmax() != y)
    assert (wrong + 1) / (len(labels) + 2) <= MAX_FALSE_POSITIVES
    assert threshold == EarlyNaiveBayes(train, 1.0, lambda s: s.attributes["person"]).threshold


def test_evaluate_on_recordings_defaults_to_the_evidence_recogniser_with_both_baselines(tmp_path, capsys):
    out = tmp_path / "r.json"
    assert main(["--no-progress", "evaluate", "--sequences", KSCGR, "--leave-one-group-out", "subject",
                 "--json", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "A2SN (evidence)" in printed and "early naive Bayes" in printed and "s CPU" in printed
    result = json.loads(out.read_text())
    assert result["recogniser"] == "evidence" and len(result["folds"]) == 5
    assert result["early_baseline"]["name"] == "early naive Bayes"
    assert all(f["threshold"] > 0 and f["smoothing"] > 0 and 0.5 <= f["early_threshold"] < 1 for f in result["folds"])


def test_the_thesis_formalism_reports_the_early_baseline_too(tmp_path):
    out = tmp_path / "r.json"
    assert main(["--no-progress", "evaluate", "--sequences", KSCGR, "--leave-one-group-out", "subject",
                 "--recogniser", "states", "--json", str(out)]) == 0
    result = json.loads(out.read_text())
    assert (result["alpha"], result["beta"]) == (5.0, 10.0) and "early_baseline" in result


def test_options_of_the_thesis_formalism_are_refused_with_the_evidence_recogniser():
    check_error(a2sn("evaluate", "--sequences", KSCGR, "--leave-one-group-out", "subject", "--recogniser", "evidence",
                     "--alpha", "1"), 2, "--alpha belong(s) to --recogniser states")


def test_classifiers_print_the_early_decisions_of_the_early_baseline(tmp_path):
    recs = [("s%d_%s" % (s, a), a, "s%d" % s, objs) for s in range(12)
            for a, objs in (("tea", ["mug", "teabag"]), ("soup", ["pot", "mug"]))]
    result = a2sn("classifiers", "--sequences", write_csv(tmp_path / "s.csv", recs), "--leave-one-group-out",
                  "subject")
    assert result.returncode == 0
    assert "early naive Bayes, early decisions: TP 100.0 %, FP 0.0 %, undetected 0.0 %" in result.stdout


@pytest.mark.parametrize("csv_path, rule, best_of_classifiers_margin", [(KSCGR, "subject", 0.04),
                                                                         (BREAKFAST, "split", 0.02)])
def test_acceptance_on_the_shipped_recordings(csv_path, rule, best_of_classifiers_margin, tmp_path):
    """On real recordings A2SN's forced choice is within the margin of the best standard classifier at
    25/50/75 % and at the end, FP <= 5 %, TP at least the early baseline's."""
    from a2sn.standard_classifiers import classifiers_protocol
    from a2sn.evidence_protocols import logo_protocol
    result = logo_protocol(csv_path, rule, 1.0)
    best = classifiers_protocol(csv_path, rule)["classifiers"]
    for key in ("accuracy_at_25", "accuracy_at_50", "accuracy_at_75", "accuracy_at_end"):
        assert result[key] >= max(r[key] for r in best) - best_of_classifiers_margin - 1e-9, key
    assert result["false_positive_rate"] <= 0.05 + 1e-9
    assert result["true_positive_rate"] >= result["early_baseline"]["true_positive_rate"]
