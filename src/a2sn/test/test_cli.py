import json
import os
import subprocess
import sys

import pytest
import yaml

from conftest import MASTER_SEQUENCES, PACKAGE, shared_data
from a2sn.cli import main

SCRIPT = os.path.join(PACKAGE, "scripts", "a2sn")


def a2sn(*argv):
    """Run the launcher script the way a user does, on Debian's interpreter."""
    env = dict(os.environ, PYTHONPATH=os.path.join(PACKAGE, "src"))
    return subprocess.run(["/usr/bin/python3", SCRIPT, "--no-progress"] + list(argv), env=env,
                          capture_output=True, text=True, timeout=120)


def check_error(result, status, text):
    assert result.returncode == status
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and text in lines[0], result.stderr


def test_unknown_object_exits_2_with_one_line(tmp_path):
    bad = tmp_path / "m.yaml"
    bad.write_text("objects: [mug]\nactions: {a: {steps: [[{object: tea, event: present, min_s: 1, max_s: 2}]]}}")
    check_error(a2sn("evaluate", "--master-sequences", str(bad), "--tests", "5"), 2, "unknown object 'tea'")


def test_bad_yaml_exits_2(tmp_path):
    bad = tmp_path / "m.yaml"
    bad.write_text("objects: [mug\n")
    check_error(a2sn("build", "--master-sequences", str(bad), "--out", str(tmp_path / "g")), 2, "invalid YAML")


def test_bad_csv_exits_2(tmp_path):
    bad = tmp_path / "s.csv"
    bad.write_text("sequence,action,object\n")
    check_error(a2sn("build", "--sequences", str(bad), "--out", str(tmp_path / "g")), 2, "missing column")


@pytest.mark.parametrize("option, value, text", [("--alpha", "-1", "alpha must be >= 0"),
                                                 ("--beta", "0", "beta must be > 0"),
                                                 ("--decay", "1.5", "decay must be in (0, 1)"),
                                                 ("--gamma", "-1", "gamma must be a number >= 0"),
                                                 ("--false-positive-cost", "-1", "must be >= 0")])
def test_out_of_range_parameters_exit_2(option, value, text):
    check_error(a2sn("evaluate", "--master-sequences", MASTER_SEQUENCES, "--tests", "5", option, value), 2, text)


def test_usage_error_is_one_line_exit_2():
    check_error(a2sn("evaluate", "--tests", "5"), 2, "one of the arguments")


def test_train_params_with_fixed_alpha_is_refused(capsys):
    assert main(["evaluate", "--master-sequences", MASTER_SEQUENCES, "--train-params", "--alpha", "1"]) == 2
    assert "do not give --alpha" in capsys.readouterr().err


def test_unwritable_output_exits_1(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("")
    status = main(["--no-progress", "build", "--master-sequences", MASTER_SEQUENCES, "--out", str(blocker / "g")])
    assert status == 1 and len(capsys.readouterr().err.strip().splitlines()) == 1


def test_evaluate_prints_table_and_writes_json_keys(tmp_path, capsys):
    out = tmp_path / "r.json"
    assert main(["--no-progress", "evaluate", "--recogniser", "states", "--master-sequences", MASTER_SEQUENCES,
                 "--tests", "40", "--seed", "3", "--json", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "True Positives" in printed and "thesis Table 15.1" in printed and "83.6 %" in printed
    result = json.loads(out.read_text())
    for key in ("n_tests", "true_positive_rate", "false_positive_rate", "undetected_rate", "mean_edt",
                "mean_cod", "alpha", "beta"):
        assert key in result
    assert result["n_tests"] == 40 and (result["alpha"], result["beta"]) == (5.0, 10.0)


def without_timing(doc):
    """``doc`` without its CPU times (``*_cpu_s``), which no seed fixes."""
    if isinstance(doc, dict):
        return {k: without_timing(v) for k, v in doc.items() if not k.endswith("_cpu_s")}
    return [without_timing(v) for v in doc] if isinstance(doc, list) else doc


def test_evaluate_is_deterministic_for_a_seed(tmp_path):
    runs = []
    for name in ("a", "b"):
        out = tmp_path / (name + ".json")
        main(["--no-progress", "evaluate", "--master-sequences", MASTER_SEQUENCES, "--tests", "30", "--seed", "9",
              "--json", str(out)])
        runs.append(without_timing(json.loads(out.read_text())))
    assert runs[0] == runs[1]


def test_build_then_plot_from_the_graph_directory(tmp_path, capsys):
    graphs = tmp_path / "graphs"
    assert main(["--no-progress", "build", "--recogniser", "states", "--master-sequences", MASTER_SEQUENCES,
                 "--out", str(graphs)]) == 0
    assert sorted(os.listdir(graphs)) == ["cacao.yaml", "cereals.yaml", "coffee.yaml", "decision.yaml"]
    assert main(["plot", "--graphs", str(graphs), "--events", "31-41-91-61-32-62-42", "--action", "coffee",
                 "--out", str(tmp_path / "png")]) == 0
    for name in ("max_values.png", "graph_coffee.png"):
        assert (tmp_path / "png" / name).read_bytes()[:4] == b"\x89PNG"
    assert "recognised coffee" in capsys.readouterr().out


def test_plot_rejects_an_unknown_action(tmp_path):
    check_error(a2sn("plot", "--master-sequences", MASTER_SEQUENCES, "--action", "tea", "--out", str(tmp_path)),
                2, "unknown action 'tea'")


def test_bench_writes_both_timings_their_ratio_and_a_png(tmp_path):
    out, png = tmp_path / "b.json", tmp_path / "b.png"
    assert main(["--no-progress", "bench", "--max-graphs", "6", "--nodes-per-graph", "20", "--repeats", "5",
                 "--reference-repeats", "2", "--json", str(out), "--png", str(png)]) == 0
    rows = json.loads(out.read_text())["rows"]
    assert [r["n_graphs"] for r in rows] == [3, 6]
    assert all(r["ratio"] == pytest.approx(r["networkx_ms"] / r["fast_ms"]) for r in rows)
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_csv_train_test_evaluation_reports_the_baseline(tmp_path):
    header = "sequence,action,object,event,start_s,end_s\n"
    rows = ["s%d,%s,%s,present,0,9\ns%d,%s,mug,present,2,9\n" % (i, a, o, i, a)
            for i, (a, o) in enumerate([("tea", "teabag"), ("tea", "teabag"), ("soup", "pot"), ("soup", "pot")])]
    train, test = tmp_path / "train.csv", tmp_path / "test.csv"
    train.write_text(header + "".join(rows))
    test.write_text(header + "".join(rows[::2]))
    out = tmp_path / "r.json"
    assert main(["--no-progress", "evaluate", "--train-sequences", str(train), "--test-sequences", str(test),
                 "--alpha", "1", "--beta", "0.1", "--json", str(out)]) == 0
    result = json.loads(out.read_text())
    assert result["true_positive_rate"] == 1.0 and result["accuracy"] == 1.0
    assert result["baseline"]["name"] == "naive Bayes" and "accuracy" in result["baseline"]


def test_leave_one_group_out_needs_an_existing_column(tmp_path):
    csv = tmp_path / "s.csv"
    csv.write_text("sequence,action,object,event,start_s,end_s\ns1,a,mug,present,0,1\n")
    check_error(a2sn("evaluate", "--sequences", str(csv), "--leave-one-group-out", "subject"), 2,
                "no column 'subject'")


def test_kscgr_leave_one_subject_out_runs_on_the_shipped_csv(tmp_path):
    shared_data("activity", "kscgr")  # the shipped CSV is made from it; skip where it is absent
    out = tmp_path / "k.json"
    assert main(["--no-progress", "evaluate", "--sequences", os.path.join(PACKAGE, "data", "kscgr_sequences.csv"),
                 "--leave-one-group-out", "subject", "--json", str(out)]) == 0
    result = json.loads(out.read_text())
    assert result["n_tests"] == 25 and len(result["folds"]) == 5
    assert 0 <= result["accuracy"] <= 1 and 0 <= result["baseline"]["accuracy"] <= 1


def test_module_imports_neither_rospy_nor_matplotlib():
    code = ("import sys, pkgutil, importlib, a2sn\n"
            "for m in pkgutil.iter_modules(a2sn.__path__):\n"
            "    if m.name != 'ros_node': importlib.import_module('a2sn.' + m.name)\n"
            "bad = [m for m in ('rospy', 'matplotlib', 'kitchen_msgs') if m in sys.modules]\n"
            "sys.exit(('imported: ' + ', '.join(bad)) if bad else 0)\n")
    env = dict(os.environ, PYTHONPATH=os.path.join(PACKAGE, "src"))
    result = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


def _tiny_csv(tmp_path):
    header = "sequence,action,object,event,start_s,end_s,subject\n"
    rows = "".join("s%d%s,%s,%s,present,0,9,p%d\ns%d%s,%s,mug,present,2,9,p%d\ns%d%s,%s,%s,moving,4,9,p%d\n"
                   % (i, a, a, o, i, i, a, a, i, i, a, a, o, i)
                   for i in range(3) for a, o in (("tea", "teabag"), ("soup", "pot")))
    path = tmp_path / "s.csv"
    path.write_text(header + rows)
    return path


def test_noise_and_nearest_matching_options_on_a_tiny_csv(tmp_path):
    csv, out = _tiny_csv(tmp_path), tmp_path / "r.json"
    argv = ["--no-progress", "evaluate", "--sequences", str(csv), "--leave-one-group-out", "subject",
            "--matching", "nearest", "--missing-penalty", "0.5", "--alpha", "0.1", "--beta", "0.1",
            "--drop-events", "0.3", "--spurious-events", "0.3", "--seed", "3", "--json", str(out)]
    assert main(argv) == 0
    first = json.loads(out.read_text())
    assert first["matching"] == {"mode": "nearest", "missing_penalty": 0.5, "count_repeats": False}
    assert first["noise"] == {"drop_events": 0.3, "spurious_events": 0.3, "confusion": None}
    for key in ("accuracy_at_25", "accuracy_at_50", "accuracy_at_75", "accuracy_at_end"):
        assert 0 <= first[key] <= 1 and 0 <= first["baseline"][key] <= 1
    assert main(argv) == 0 and json.loads(out.read_text()) == first  # the seed fixes the noise
    assert main(argv[:-2] + ["--drop-events", "0", "--spurious-events", "0", "--json", str(out)]) == 0
    assert json.loads(out.read_text())["accuracy_at_end"] == 1.0  # without noise the tiny task is easy


def test_confusion_option_on_the_thesis_protocol(tmp_path):
    out = tmp_path / "r.json"
    confusion = os.path.join(PACKAGE, "config", "thesis_confusion.yaml")
    assert main(["--no-progress", "evaluate", "--master-sequences", MASTER_SEQUENCES, "--tests", "20",
                 "--confusion", confusion, "--json", str(out)]) == 0
    assert json.loads(out.read_text())["noise"]["confusion"] == confusion


@pytest.mark.parametrize("argv, text", [
    (["--drop-events", "1.5"], "--drop-events must be a probability"),
    (["--missing-penalty", "1"], "need --matching nearest"),
    (["--noisy-validation"], "needs --train-params")])
def test_bad_noise_and_matching_options_exit_2(argv, text):
    check_error(a2sn("evaluate", "--master-sequences", MASTER_SEQUENCES, "--tests", "5", *argv), 2, text)


def test_build_records_nearest_matching_for_the_node(tmp_path):
    csv, out = _tiny_csv(tmp_path), tmp_path / "g"
    assert main(["--no-progress", "build", "--sequences", str(csv), "--matching", "nearest", "--out", str(out)]) == 0
    from a2sn.action_recogniser import load_graphs
    _, params = load_graphs(graphs_dir=str(out))
    assert params["matching"].missing_penalty == 0.25


def test_fixed_gamma_and_likelihood_weights_are_recorded_by_build(tmp_path):
    csv, out = _tiny_csv(tmp_path), tmp_path / "g"
    assert main(["--no-progress", "build", "--sequences", str(csv), "--event-weights", "likelihood",
                 "--gamma", "1", "--matching", "nearest", "--out", str(out)]) == 0
    doc = yaml.safe_load((out / "decision.yaml").read_text())
    assert doc["gamma"] == 1.0 and doc["event_weights"] == "likelihood"
    weights = {e["weight"] for e in yaml.safe_load((out / "tea.yaml").read_text())["edges"]}
    assert max(weights) > 1.0  # teabag events are tea's own


def test_train_params_with_fixed_gamma_is_refused(capsys):
    assert main(["evaluate", "--master-sequences", MASTER_SEQUENCES, "--train-params", "--gamma", "1"]) == 2
    assert "do not give --alpha/--beta/--gamma" in capsys.readouterr().err
