import math

import numpy as np
import pytest

from a2sn.decision import NONE
from a2sn.metrics import evaluate_runs

N = NONE


def run(decisions, label=0, trace=None, duration=None, dt=1.0):
    decisions = np.array(decisions)
    if trace is None:
        trace = np.ones((len(decisions), 2))
    return evaluate_runs([np.asarray(trace, float)], [decisions], [label], [duration or len(decisions) * dt], dt)


def test_first_decision_correct_is_a_true_positive():
    r = run([N, 0, 0, 0])
    assert (r["true_positive_rate"], r["false_positive_rate"], r["undetected_rate"]) == (1.0, 0.0, 0.0)


def test_first_decision_wrong_is_a_false_positive_even_if_corrected_later():
    r = run([N, 1, 0, 0])
    assert (r["true_positive_rate"], r["false_positive_rate"]) == (0.0, 1.0)


def test_no_decision_is_undetected():
    assert run([N, N, N])["undetected_rate"] == 1.0


def test_edt_is_end_of_first_tick_of_consistent_detection_over_runtime():
    # decided at tick 1 (ends at 2 s), never contradicted: EDT = 2 / 10.
    assert run([N, 0, N, 0, 0], duration=10.0)["mean_edt"] == pytest.approx(0.2)


def test_edt_waits_until_the_last_wrong_decision():
    # correct at tick 0, wrong at tick 2, correct again from tick 3 (ends at 4 s).
    assert run([0, 0, 1, 0, 0], duration=5.0)["mean_edt"] == pytest.approx(0.8)


def test_edt_is_one_when_a_true_positive_is_overturned_for_good():
    assert run([0, 1, 1], duration=3.0)["mean_edt"] == 1.0


def test_cod_at_first_decision_and_acod_over_runtime():
    trace = [[0.0, 0.0], [6.0, 2.0], [8.0, 2.0], [1.0, 0.0]]
    r = run([N, 0, 0, 0], trace=trace)
    assert r["mean_cod"] == pytest.approx(3.0)
    assert r["mean_acod"] == pytest.approx((3.0 + 4.0) / 2)  # ticks with the other graph at 0 are skipped


def test_infinite_cod_is_counted_not_averaged():
    r = run([0, 0], trace=[[1.0, 0.0], [2.0, 0.0]])
    assert r["mean_cod"] is None and r["n_cod_infinite"] == 1


def test_accuracy_is_the_strict_forced_choice_at_the_end():
    assert run([N, N], trace=[[0, 0], [2, 1]])["accuracy"] == 1.0
    assert run([N, N], trace=[[0, 0], [1, 1]])["accuracy"] == 0.0


def test_rates_average_over_sequences():
    traces = [np.ones((3, 2))] * 4
    decisions = [np.array(d) for d in ([N, 0, 0], [1, 1, 1], [N, N, N], [0, 0, 0])]
    r = evaluate_runs(traces, decisions, [0, 0, 0, 0], [3.0] * 4, 1.0)
    assert (r["true_positive_rate"], r["false_positive_rate"], r["undetected_rate"]) == (0.5, 0.25, 0.25)
    assert r["mean_edt"] == pytest.approx((2 / 3 + 1 / 3) / 2)
    assert not math.isnan(r["mean_acod"])


def test_accuracy_at_fractions_is_the_forced_choice_after_that_share_of_the_ticks():
    # 4 ticks: 25 % -> tick 0, 50 % -> tick 1, 75 % -> tick 2, end -> tick 3
    r = run([N] * 4, trace=[[2, 1], [1, 2], [2, 1], [1, 1]])
    assert (r["accuracy_at_25"], r["accuracy_at_50"], r["accuracy_at_75"], r["accuracy_at_end"]) == (1, 0, 1, 0)
    assert r["accuracy"] == r["accuracy_at_end"]
