"""a2sn build --master-sequences and --sequences together: generated and recorded actions in one graph dir."""
import os

import yaml

from conftest import MASTER_SEQUENCES, PACKAGE
from test_cli import a2sn, check_error
from a2sn.evidence_files import load_model_dir
from a2sn.graph import load_graph_dir

MODELS = os.path.join(os.path.dirname(PACKAGE), "kitchen_recognition", "models", "improved_reject")
LABELS = os.path.join(PACKAGE, "config", "labels.yaml")


def tea_csv(path, names=("tea_1", "tea_2"), action="tea", new_object="teabox"):
    rows = ["sequence,action,object,event,start_s,end_s"]
    for i, name in enumerate(names):
        rows += ["%s,%s,mug,present,0.0,%d" % (name, action, 30 + i),
                 "%s,%s,%s,present,%d,%d" % (name, action, new_object, 4 + i, 30 + i),
                 "%s,%s,%s,moving,%d,%d" % (name, action, new_object, 12 + i, 20 + i),
                 "%s,%s,sugar,present,20,%d" % (name, action, 30 + i)]
    path.write_text("\n".join(rows) + "\n")
    return str(path)


def test_the_default_recogniser_learns_master_and_recorded_actions_together(tmp_path):
    result = a2sn("build", "--master-sequences", MASTER_SEQUENCES, "--sequences", tea_csv(tmp_path / "tea.csv"),
                  "--out", str(tmp_path / "g"))
    assert result.returncode == 0, result.stderr
    model, _ = load_model_dir(str(tmp_path / "g"))
    master = yaml.safe_load(open(MASTER_SEQUENCES))
    assert model.actions == sorted(list(master["actions"]) + ["tea"])
    assert model.objects == master["objects"] + ["teabox"]  # the file's ids kept, the new object after them
    tea = {g.action: g for g in model.graphs}["tea"]
    assert tea.n_sequences == 2  # both recordings pooled into the one graph
    # generated and recorded actions see moving events differently: their shares of kinds are pooled
    assert model.pooled_kinds and yaml.safe_load(open(tmp_path / "g" / "decision.yaml"))["pooled_kinds"] is True
    assert "pooled kinds" in result.stdout


def test_master_and_recorded_actions_share_one_dir(tmp_path):
    master_only, mixed = tmp_path / "master", tmp_path / "mixed"
    assert a2sn("build", "--recogniser", "states", "--master-sequences", MASTER_SEQUENCES,
                "--out", str(master_only)).returncode == 0
    result = a2sn("build", "--recogniser", "states", "--master-sequences", MASTER_SEQUENCES,
                  "--sequences", tea_csv(tmp_path / "tea.csv"), "--out", str(mixed))
    assert result.returncode == 0, result.stderr
    before, after = load_graph_dir(str(master_only)), load_graph_dir(str(mixed))
    master_objects = yaml.safe_load(open(MASTER_SEQUENCES))["objects"]
    assert [g.action for g in after] == sorted([g.action for g in before] + ["tea"])
    assert after[0].objects == master_objects + ["teabox"]  # the file's ids kept, the new object after them
    by_action = {g.action: g for g in after}
    for g in before:  # the master actions are the graphs a build from the file alone gives
        assert (by_action[g.action].n_nodes, by_action[g.action].n_edges) == (g.n_nodes, g.n_edges)
        assert sorted(by_action[g.action].graph.edges(keys=True)) == sorted(g.graph.edges(keys=True))
    assert by_action["tea"].n_nodes == 1 + 4 + 0  # start, then the four onsets of both recordings (same order)


def test_a_rebuild_leaves_no_graph_of_an_action_no_longer_built(tmp_path):
    out = tmp_path / "g"
    assert a2sn("build", "--master-sequences", MASTER_SEQUENCES, "--sequences", tea_csv(tmp_path / "tea.csv"),
                "--out", str(out)).returncode == 0
    assert a2sn("build", "--master-sequences", MASTER_SEQUENCES, "--out", str(out)).returncode == 0
    assert "tea.yaml" not in os.listdir(out)
    assert "tea" not in load_model_dir(str(out))[0].actions
    assert not [n for n in os.listdir(out) if n.startswith(".build")]


def test_an_action_given_twice_is_one_line(tmp_path):
    csv = tea_csv(tmp_path / "coffee.csv", action="coffee")
    check_error(a2sn("build", "--master-sequences", MASTER_SEQUENCES, "--sequences", csv, "--out", str(tmp_path / "g")),
                2, "action coffee is given twice")
    assert not (tmp_path / "g").exists()


def test_a_sequence_given_twice_is_one_line(tmp_path):
    one, two = tea_csv(tmp_path / "a.csv"), tea_csv(tmp_path / "b.csv")
    check_error(a2sn("build", "--sequences", one, two, "--out", str(tmp_path / "g")), 2, "sequence tea_1 is given twice")


def test_an_object_the_recogniser_never_reports_is_one_line_and_nothing_overwritten(tmp_path):
    out = tmp_path / "g"
    assert a2sn("build", "--master-sequences", MASTER_SEQUENCES, "--out", str(out)).returncode == 0
    before = {n: (out / n).read_text() for n in os.listdir(out)}
    csv = tea_csv(tmp_path / "tea.csv", new_object="jamjar")
    check_error(a2sn("build", "--master-sequences", MASTER_SEQUENCES, "--sequences", csv, "--models", MODELS,
                     "--labels", LABELS, "--out", str(out)), 2, "names object 'jamjar', which the recogniser model")
    assert {n: (out / n).read_text() for n in os.listdir(out)} == before


def test_objects_the_recogniser_reports_pass_the_check(tmp_path):
    csv = tea_csv(tmp_path / "yogurt.csv", action="snack", new_object="yogurt")
    result = a2sn("build", "--master-sequences", MASTER_SEQUENCES, "--sequences", csv, "--models", MODELS,
                  "--labels", LABELS, "--out", str(tmp_path / "g"))
    assert result.returncode == 0, result.stderr


def test_neither_source_is_one_line(tmp_path):
    check_error(a2sn("build", "--out", str(tmp_path / "g")), 2, "give --master-sequences, --sequences or both")
