"""The Bayes oracle behind ``a2sn oracle`` (an upper bound, not a recogniser)."""
import json
import os

import numpy as np
import pytest

from conftest import MASTER_SEQUENCES, PACKAGE, sequence
from a2sn.cli import main
from a2sn.event_noise import EventNoise
from a2sn.oracle import Oracle, first_activation_order
from a2sn.sequences import SequenceGenerator

THESIS_CONFUSION = os.path.join(PACKAGE, "config", "thesis_confusion.yaml")


def test_an_event_already_active_is_no_new_information():
    assert first_activation_order(sequence([91, 41, 91, 42, 41], held=True)) == (91, 41, 42)


def test_posterior_follows_the_orders_the_actions_produce():
    generators = {"x": SequenceGenerator([[(91, 1, 1)], [(11, 1, 1), (21, 1, 1)]], "x"),
                  "y": SequenceGenerator([[(91, 1, 1)], [(21, 1, 1)]], "y")}
    oracle = Oracle(generators, EventNoise(), 200, np.random.default_rng(0))
    assert oracle.posterior((91,)) == pytest.approx([0.5, 0.5])
    assert oracle.posterior((91, 11)) == pytest.approx([1.0, 0.0])
    assert oracle.posterior((91, 21))[1] == pytest.approx(2 / 3, abs=0.1)  # x starts with 21 half the time
    assert oracle.decide((91, 21, 11), 0.9) == 0 and oracle.decide((91,), 0.9) is None


def test_oracle_is_perfect_without_noise_and_not_with_the_thesis_confusion(tmp_path):
    out = tmp_path / "o.json"
    argv = ["--no-progress", "oracle", "--master-sequences", MASTER_SEQUENCES, "--samples", "1500", "--tests", "100",
            "--thresholds", "0.7,0.9", "--json", str(out)]
    assert main(argv) == 0
    clean = json.loads(out.read_text())
    assert clean["accuracy_at_end"] == 1.0 and all(r["true_positive_rate"] == 1.0 for r in clean["thresholds"])
    assert main(argv + ["--confusion", THESIS_CONFUSION]) == 0
    confused = json.loads(out.read_text())
    assert 0.85 < confused["accuracy_at_end"] < 1.0
    assert all(r["true_positive_rate"] < 0.97 for r in confused["thresholds"])


def test_bad_thresholds_exit_2(capsys):
    assert main(["oracle", "--master-sequences", MASTER_SEQUENCES, "--thresholds", "0,1"]) == 2
    assert "thresholds must be posteriors" in capsys.readouterr().err
