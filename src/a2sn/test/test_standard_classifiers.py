import json
import os

from conftest import PACKAGE
from test_cli import a2sn, check_error
from a2sn.experiments import logo_protocol
from a2sn.settings import Settings
from a2sn.standard_classifiers import CLASSIFIERS, classifiers_protocol

KSCGR = os.path.join(PACKAGE, "data", "kscgr_sequences.csv")
KEYS = ("accuracy_at_25", "accuracy_at_50", "accuracy_at_75", "accuracy_at_end")


def write_csv(path, recordings):
    """recordings: (name, action, subject, [objects in onset order, one per second])."""
    rows = ["sequence,action,object,event,start_s,end_s,subject"]
    for name, action, subject, objects in recordings:
        rows += ["%s,%s,%s,present,%d,%d,%s" % (name, action, obj, t, t + 1, subject) for t, obj in enumerate(objects)]
    path.write_text("\n".join(rows) + "\n")
    return str(path)


def rows_by_name(result):
    return {r["name"]: r for r in result["classifiers"]}


def test_onset_counts_row_is_the_baseline_of_evaluate():
    rows = rows_by_name(classifiers_protocol(KSCGR, "subject"))
    baseline = logo_protocol(KSCGR, "subject", Settings())["baseline"]
    assert all(rows["naive Bayes, onset counts"][k] == baseline[k] for k in KEYS)
    assert [r["name"] for r in classifiers_protocol(KSCGR, "subject")["classifiers"]] == [n for n, _ in CLASSIFIERS]


def test_only_the_pairs_tell_apart_actions_that_differ_in_order(tmp_path):
    # Both actions use mug and milk once; "tea" puts the mug first, "latte" the milk.
    recordings = [("s%d_%s" % (s, a), a, "s%d" % s, objs) for s in range(3)
                  for a, objs in (("tea", ["mug", "milk"]), ("latte", ["milk", "mug"]))]
    result = classifiers_protocol(write_csv(tmp_path / "s.csv", recordings), "subject")
    rows = rows_by_name(result)
    assert rows["naive Bayes, onsets and onset pairs"]["accuracy_at_end"] == 1.0
    assert rows["naive Bayes, onset counts"]["accuracy_at_end"] == 0.0  # a tie is not a right answer
    assert rows["Bernoulli, events seen"]["accuracy_at_end"] == 0.0
    assert len(result["missed_at_end_by_all"]) == 0


def test_a_recording_no_classifier_gets_is_named(tmp_path):
    recordings = [("s%d_%s" % (s, a), a, "s%d" % s, objs) for s in range(3)
                  for a, objs in (("tea", ["mug", "teabag"]), ("latte", ["milk", "glass"]))]
    recordings.append(("s0_odd", "tea", "s0", ["milk", "glass"]))  # a tea made like a latte
    result = classifiers_protocol(write_csv(tmp_path / "s.csv", recordings), "subject")
    assert result["missed_at_end_by_all"] == ["s0_odd"]
    assert rows_by_name(result)["naive Bayes, onset counts"]["accuracy_at_end"] == 6 / 7


def test_cli_prints_the_table_and_writes_json(tmp_path):
    out = tmp_path / "c.json"
    result = a2sn("classifiers", "--sequences", KSCGR, "--leave-one-group-out", "subject", "--json", str(out))
    assert result.returncode == 0, result.stderr
    assert "naive Bayes, onset counts" in result.stdout and "wrong at the end for every classifier" in result.stdout
    assert json.loads(out.read_text())["n_tests"] == 25


def test_one_group_exits_2_with_one_line(tmp_path):
    csv = write_csv(tmp_path / "s.csv", [("a1", "tea", "s0", ["mug"]), ("b1", "latte", "s0", ["milk"])])
    check_error(a2sn("classifiers", "--sequences", csv, "--leave-one-group-out", "subject"), 2,
                "at least 2 groups")


def test_a_rate_of_zero_exits_2_with_one_line():
    check_error(a2sn("classifiers", "--sequences", KSCGR, "--leave-one-group-out", "subject", "--rate", "0"), 2,
                "rate must be a number of Hz > 0")
