"""Perception known at training time (--train-confusion): perceived copies of the training
sequences build the graphs; the tests are never touched."""
import json
import os

import numpy as np
import pytest
import yaml

from conftest import MASTER_SEQUENCES, PACKAGE, sequence
from a2sn.action_recogniser import load_graphs
from a2sn.cli import main
from a2sn.errors import A2SNError
from a2sn.experiments import fit, perceived_training
from a2sn.objects import KitchenObjects
from a2sn.settings import Settings
from a2sn.state import State

OBJECTS = KitchenObjects(["a", "b", "mug"])
TRAIN = {"x": [sequence([31, 11, 12], "x", held=True)], "y": [sequence([31, 21, 22], "y", held=True)]}
THESIS_CONFUSION = os.path.join(PACKAGE, "config", "thesis_confusion.yaml")


@pytest.fixture
def a_read_as_b(tmp_path):
    """The perception takes object a for b every time."""
    path = tmp_path / "confusion.yaml"
    path.write_text(yaml.safe_dump({"labels": ["a", "b", "mug"], "matrix": [[0, 1, 0], [0, 1, 0], [0, 0, 1]]}))
    return str(path)


def test_without_a_confusion_the_training_sequences_stay_as_they_are():
    assert perceived_training(TRAIN, OBJECTS, Settings(), None) is TRAIN


def test_perceived_copies_are_added_to_the_clean_sequences(a_read_as_b):
    settings = Settings(train_confusion=a_read_as_b, train_copies=3)
    perceived = perceived_training(TRAIN, OBJECTS, settings, np.random.default_rng(0))
    x = perceived["x"]
    assert len(x) == 4 and x[0] is TRAIN["x"][0]
    assert all(s.onsets() == [31, 21, 22] and s.action == "x" for s in x[1:])
    assert [s.onsets() for s in perceived["y"]] == [[31, 21, 22]] * 4  # b is read as b


def test_graphs_hold_the_states_the_perception_passes_through(a_read_as_b):
    settings = Settings(train_confusion=a_read_as_b, train_copies=1)
    (x, _), _ = fit(TRAIN, OBJECTS, settings, rng=np.random.default_rng(0))
    states = {state for _, state in x.graph.nodes(data="state")}
    assert State([31, 11]) in states and State([31, 21]) in states


def test_leave_one_out_training_with_perceived_copies_is_refused(a_read_as_b):
    # a held-out sequence would still be in the graphs through its copies
    with pytest.raises(A2SNError, match="needs generated validation"):
        fit(TRAIN, OBJECTS, Settings(train_params=True, train_confusion=a_read_as_b), rng=np.random.default_rng(0))


def test_perceived_graphs_recognise_confused_tests_better_than_clean_ones(tmp_path):
    argv = ["--no-progress", "evaluate", "--master-sequences", MASTER_SEQUENCES, "--tests", "60",
            "--validation", "20", "--train-params", "--confusion", THESIS_CONFUSION]
    runs = {}
    for name, extra in (("clean", []), ("perceived", ["--train-confusion", THESIS_CONFUSION, "--train-copies", "5"])):
        out = tmp_path / ("%s.json" % name)
        assert main(argv + extra + ["--json", str(out)]) == 0
        runs[name] = json.loads(out.read_text())
    assert runs["perceived"]["train_confusion"] == "thesis_confusion.yaml" and "train_confusion" not in runs["clean"]
    assert runs["perceived"]["true_positive_rate"] > runs["clean"]["true_positive_rate"] + 0.05, runs
    assert runs["perceived"]["accuracy_at_end"] > runs["clean"]["accuracy_at_end"]


def test_build_records_the_training_perception(tmp_path):
    out = tmp_path / "g"
    assert main(["--no-progress", "build", "--master-sequences", MASTER_SEQUENCES, "--train-confusion",
                 THESIS_CONFUSION, "--train-copies", "2", "--matching", "nearest", "--out", str(out)]) == 0
    doc = yaml.safe_load((out / "decision.yaml").read_text())
    assert doc["train_confusion"] == "thesis_confusion.yaml" and doc["train_copies"] == 2
    graphs, params = load_graphs(graphs_dir=str(out))  # what the node runs
    assert params["matching"].missing_penalty == 0.25
    cacao = next(g for g in graphs if g.action == "cacao")
    assert State([91, 61, 41]) in {state for _, state in cacao.graph.nodes(data="state")}  # cacao seen as coffee


def test_train_copies_below_one_exit_2(capsys):
    assert main(["--no-progress", "evaluate", "--master-sequences", MASTER_SEQUENCES, "--tests", "5",
                 "--train-confusion", THESIS_CONFUSION, "--train-copies", "0"]) == 2
    assert "--train-copies must be >= 1" in capsys.readouterr().err
