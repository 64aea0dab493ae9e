import numpy as np
import pytest

from conftest import sequence
from a2sn.decision import NONE, decide_trace
from a2sn.errors import A2SNError
from a2sn.objects import KitchenObjects
from a2sn.settings import EVENT_WEIGHT_RULES
from a2sn.training import EVENT_WEIGHTS, build_graphs, event_specificity, likelihood_bases, search_decision, train

OBJECTS = KitchenObjects(["a", "b", "c", "d", "mug"])
TRAIN = {"x": [sequence([51, 11, 12], "x", held=True), sequence([11, 51, 12], "x", held=True)],
         "y": [sequence([51, 21, 22], "y", held=True), sequence([21, 51, 22], "y", held=True)]}


def test_specificity_of_shared_and_own_events():
    spec = event_specificity(TRAIN)
    assert spec["x"][51] == pytest.approx(0.5) and spec["x"][11] == pytest.approx(1.0)


def test_edge_weights_favour_events_that_tell_actions_apart():
    x, y = build_graphs(TRAIN, OBJECTS, gamma=2.0)
    weights = {d["trigger"]: d["weight"] for _, _, d in x.graph.edges(data=True)}
    assert weights[51] == pytest.approx(1.0) and weights[11] == pytest.approx(4.0)  # (K * P)^gamma, K = 2


def test_gamma_zero_keeps_the_thesis_uniform_weights():
    for g in build_graphs(TRAIN, OBJECTS, gamma=0.0):
        assert {d["weight"] for _, _, d in g.graph.edges(data=True)} == {1.0}


def test_search_decision_finds_parameters_that_separate_the_validation_traces():
    # graph 0 leads early but weakly on "y" sequences; a correct decision needs a higher beta.
    x_trace = np.array([[0.5, 0.1], [3.0, 0.2], [9.0, 0.3]])
    y_trace = np.array([[0.6, 0.1], [0.5, 4.0], [0.4, 12.0]])
    result = search_decision([x_trace, y_trace], [0, 1], [3.0, 3.0], 1.0)
    for trace, label in ((x_trace, 0), (y_trace, 1)):
        decisions = decide_trace(trace, result["alpha"], result["beta"])
        assert decisions[decisions != NONE][0] == label
    assert result["validation"]["true_positive_rate"] == 1.0


def test_leave_one_out_training_learns_from_training_sequences_only():
    result = train(TRAIN, OBJECTS, decay=0.9, dt=1.0)
    assert result["validation_source"] == "leave-one-out" and result["n_validation"] == 4
    assert result["validation"]["true_positive_rate"] == 1.0


def test_leave_one_out_needs_two_sequences_of_an_action():
    with pytest.raises(A2SNError, match="at least 2 training sequences"):
        train({"x": TRAIN["x"][:1], "y": TRAIN["y"][:1]}, OBJECTS, decay=0.9, dt=1.0)


def test_validation_of_an_untrained_action_is_rejected():
    with pytest.raises(A2SNError, match="untrained"):
        train(TRAIN, OBJECTS, 0.9, 1.0, validation=[sequence([31], action="z")])


def test_likelihood_weights_grow_with_how_often_an_event_recurs_in_one_action_only():
    train = {"x": [sequence([51, 11, 11, 11], "x"), sequence([51, 11, 12], "x")],
             "y": [sequence([51, 21, 12], "y"), sequence([21, 51, 22], "y")]}
    bases = likelihood_bases(train)
    assert bases["x"][11] > 2.0  # 11 recurs in x and never occurs in y
    assert bases["x"][12] == bases["x"][51] == 1.0  # no more likely in x than in y
    x, _ = build_graphs(train, OBJECTS, gamma=2.0, event_weights="likelihood")
    weights = {d["trigger"]: d["weight"] for _, _, d in x.graph.edges(data=True)}
    assert weights[11] == pytest.approx(bases["x"][11] ** 2) and weights[51] == pytest.approx(1.0)


def test_likelihood_weights_differ_from_specificity_on_repeated_events():
    # specificity counts a sequence once however often the event recurs in it
    train = {"x": [sequence([51, 11, 11, 11], "x")], "y": [sequence([51, 11, 21], "y")]}
    assert event_specificity(train)["x"][11] == pytest.approx(0.5)
    assert likelihood_bases(train)["x"][11] > 1.0


def test_false_positive_cost_sets_how_readily_training_decides():
    # one clear true positive; three weak leads that are right and four that are wrong
    clear, weak = np.array([[10.0, 0.1]]), np.array([[1.0, 0.5]])
    traces, labels = [clear] + [weak] * 7, [0, 0, 0, 0, 1, 1, 1, 1]
    strict = search_decision(traces, labels, [1.0] * 8, 1.0)
    lenient = search_decision(traces, labels, [1.0] * 8, 1.0, false_positive_cost=0.5)
    assert strict["validation"]["false_positive_rate"] == 0.0 and strict["beta"] > 1.0
    assert lenient["validation"]["true_positive_rate"] == 0.5 and lenient["beta"] <= 1.0


def test_every_event_weight_rule_the_settings_accept_is_implemented():
    assert sorted(EVENT_WEIGHTS) == sorted(EVENT_WEIGHT_RULES)
