"""Every input file kind of the ``a2sn`` tool, broken in the ways files break: the tool must
exit 2 with one stderr line naming the file and the problem, never a traceback.

Each case starts from a valid file, breaks it, and runs the launcher script on Debian's
interpreter. ``test_the_valid_files_are_accepted`` proves the starting points load, so
each failure is the broken part's.
"""
from concurrent.futures import ThreadPoolExecutor

import pytest
import yaml

from conftest import sequence
from test_cli import a2sn
from a2sn.graph import A2SNGraph

OBJECTS = ["mug", "milk"]
MASTER = """objects: [mug, milk]
actions:
  coffee:
    steps:
      - [{object: mug, event: present, min_s: 1, max_s: 2}, {object: milk, event: present, min_s: 1, max_s: 2}]
      - [{object: milk, event: moving, min_s: 1, max_s: 2}]
"""
CSV = """sequence,action,object,event,start_s,end_s
s1,coffee,mug,present,0,3
s1,coffee,milk,moving,1,2
s2,tea,milk,present,0,2
"""
BINARY = b"\xff\xfe\x00garbage\x80\x81"


def graph_doc():
    """A valid graph file's content: start -11-> {11} -22-> {11,22} (the end)."""
    return A2SNGraph.from_sequences([sequence([11, 22])], "coffee", OBJECTS).to_dict()


def dump(doc):
    return yaml.safe_dump(doc, sort_keys=False)


def edit(change):
    """The valid graph file with ``change(doc)`` applied."""
    doc = graph_doc()
    change(doc)
    return dump(doc)


def text_of(content):
    return content if isinstance(content, bytes) else content.encode()


# (case id, file content or None for a missing file, text the error line must contain)
GRAPH_CASES = [
    ("missing", None, "no graph YAML files"),
    ("empty", "", "not an A2SN graph"),
    ("truncated", dump(graph_doc())[:200], ""),
    ("binary", BINARY, "not UTF-8"),
    ("not-yaml", "nodes: [", "invalid YAML"),
    ("duplicate-key", dump(graph_doc()) + "action: tea\n", "duplicate key 'action'"),
    ("unknown-key", edit(lambda d: d.update(weights=[])), "unknown key 'weights'"),
    ("unknown-node-key", edit(lambda d: d["nodes"][1].update(ends=True)), "unknown key 'ends'"),
    ("unknown-edge-key", edit(lambda d: d["edges"][0].update(wieght=2.0)), "unknown key 'wieght'"),
    ("depth-string", edit(lambda d: d["nodes"][1].update(depth="1")), "id and depth must be integers"),
    ("state-not-list", edit(lambda d: d["nodes"][1].update(state=11)), "state must be a list"),
    ("end-string", edit(lambda d: d["nodes"][2].update(end="yes")), "end must be true or false"),
    ("action-list", edit(lambda d: d.update(action=["coffee"])), "'action' must be a non-empty name"),
    ("objects-string", edit(lambda d: d.update(objects="mug")), "'objects' must be a list"),
    ("weight-string", edit(lambda d: d["edges"][0].update(weight="heavy")), "need weight >= 0"),
    ("weight-bool", edit(lambda d: d["edges"][0].update(weight=True)), "need weight >= 0"),
    ("factor-wrong", edit(lambda d: d["edges"][0].update(factor=0.5)), "factor 0.5, expected 1/1"),
    ("source-string", edit(lambda d: d["edges"][0].update(source="0")), "unknown node"),
    ("edge-twice", edit(lambda d: d["edges"].append(dict(d["edges"][0]))), "given twice"),
    ("trigger-wrong", edit(lambda d: d["edges"][0].update(trigger=22)), "is not the event between"),
    ("no-edges-key", edit(lambda d: d.pop("edges")), "missing key 'edges'"),
]

DECISION = {"alpha": 1.0, "beta": 2.0, "decay": 0.9, "rate_hz": 1.0}
DECISION_CASES = [
    ("empty", "", "needs alpha, beta, decay and rate_hz"),
    ("truncated", "alpha: 1.0\nbeta: 2", "needs alpha, beta, decay and rate_hz"),
    ("binary", BINARY, "not UTF-8"),
    ("unknown-key", dump(dict(DECISION, alhpa=3.0)), "unknown key 'alhpa'"),
    ("alpha-string", dump(dict(DECISION, alpha="five")), "alpha must be a finite number"),
    ("rate-zero", dump(dict(DECISION, rate_hz=0)), "rate must be a number of Hz > 0"),
    ("matching-unknown-key", dump(dict(DECISION, matching={"mode": "nearest", "penalty": 1})),
     "unknown key 'penalty'"),
    ("matching-repeats-string", dump(dict(DECISION, matching={"mode": "nearest", "count_repeats": "no"})),
     "count_repeats must be true or false"),
    ("matching-mode", dump(dict(DECISION, matching={"mode": "closest"})), "matching must be exact or"),
]

MASTER_CASES = [
    ("missing", None, "cannot read"),
    ("empty", "", "expected a mapping with 'objects' and 'actions'"),
    ("truncated", MASTER[:120], ""),
    ("binary", BINARY, "not UTF-8"),
    ("not-yaml", "objects: [mug\n", "invalid YAML"),
    ("duplicate-action", MASTER + "  coffee: {steps: [[{object: mug, event: moving, min_s: 1, max_s: 2}]]}\n",
     "duplicate key 'coffee'"),
    ("unknown-key", MASTER + "object: [tea]\n", "unknown key 'object'"),
    ("unknown-action-key", MASTER.replace("    steps:", "    step: []\n    steps:"), "unknown key 'step'"),
    ("unknown-event-key", MASTER.replace("max_s: 2}]\n", "max_s: 2, max: 4}]\n", 1), "unknown key 'max'"),
    ("min-string", MASTER.replace("min_s: 1", "min_s: '1'", 1), "min_s and max_s numbers"),
    ("max-bool", MASTER.replace("max_s: 2", "max_s: true", 1), "min_s and max_s numbers"),
    ("object-list", MASTER.replace("object: mug", "object: [mug]", 1), "object must be a name"),
    ("kind-float", MASTER.replace("event: present", "event: 1.5", 1), "out of range 1..9"),
    ("action-number", MASTER.replace("  coffee:", "  7:"), "action names must be non-empty strings"),
    ("steps-mapping", MASTER.replace("    steps:\n", "    steps: {}\n    x:\n"), "non-empty 'steps' list"),
    ("objects-mapping", MASTER.replace("[mug, milk]", "{mug: 1}"), "'objects' must be a list"),
    ("unknown-object", MASTER.replace("object: milk", "object: tea", 1), "unknown object 'tea'"),
]

CSV_CASES = [
    ("missing", None, "cannot read"),
    ("empty", "", "missing column(s)"),
    ("header-only", CSV.splitlines()[0] + "\n", "no sequences"),
    ("truncated", CSV[:-14], "line 4: expected 6 fields"),
    ("binary", BINARY, "not UTF-8"),
    ("misspelt-column", CSV.replace("start_s", "strat_s"), "missing column(s): start_s"),
    ("start-text", CSV.replace("0,3", "zero,3"), "line 2"),
    ("end-before-start", CSV.replace("0,3", "4,3"), "need 0 <= start_s <= end_s"),
    ("end-nan", CSV.replace("0,3", "0,nan"), "need 0 <= start_s <= end_s"),
    ("unknown-kind", CSV.replace("moving", "flying"), "unknown event kind"),
    ("too-many-fields", CSV + "s3,tea,mug,present,0,1,extra\n", "line 5: expected 6 fields"),
    ("empty-object", CSV.replace("s2,tea,milk", "s2,tea,"), "empty sequence, action or object"),
]

CONFUSION = """labels: [mug, milk_brand]
objects: {milk_brand: milk}
matrix:
  - [0.9, 0.1]
  - [0.2, 0.8]
"""
CONFUSION_CASES = [
    ("missing", None, "cannot read"),
    ("empty", "", "needs 'labels' and 'matrix'"),
    ("truncated", CONFUSION[:50], "invalid YAML"),
    ("binary", BINARY, "not UTF-8"),
    ("duplicate-key", CONFUSION + "labels: [mug]\n", "duplicate key 'labels'"),
    ("unknown-key", CONFUSION + "normalise: true\n", "unknown key 'normalise'"),
    ("label-twice", CONFUSION.replace("milk_brand]", "mug]"), "label 'mug' is given twice"),
    ("objects-misspelt-label", CONFUSION.replace("{milk_brand:", "{milkbrand:"), "maps 'milkbrand'"),
    ("objects-number", CONFUSION.replace("milk_brand: milk}", "milk_brand: 3}"), "to an object name"),
    ("entry-string", CONFUSION.replace("0.9,", "'0.9',"), "square list of rows of numbers"),
    ("entry-nan", CONFUSION.replace("0.9,", ".nan,"), "square list of rows of numbers"),
    ("ragged", CONFUSION.replace("[0.2, 0.8]", "[0.2]"), "must be 2 x 2"),
    ("negative", CONFUSION.replace("0.1]", "-0.1]"), "must be 2 x 2, >= 0"),
    ("empty-row", CONFUSION.replace("[0.2, 0.8]", "[0, 0]"), "no empty row"),
]

CASES = ([("graph",) + c for c in GRAPH_CASES] + [("decision",) + c for c in DECISION_CASES]
         + [("master",) + c for c in MASTER_CASES] + [("csv",) + c for c in CSV_CASES]
         + [("confusion",) + c for c in CONFUSION_CASES])
CASE_IDS = ["%s-%s" % (kind, case) for kind, case, _, _ in CASES]


def test_the_case_count():
    """README: the number of malformed files this suite tries."""
    assert len(CASES) == 73


def write(path, content):
    if content is not None:
        path.write_bytes(text_of(content))
    return str(path)


def graph_dir(folder, graph_content=None, decision_content=None):
    graphs = folder / "graphs"
    graphs.mkdir()
    if graph_content is not None:
        write(graphs / "coffee.yaml", graph_content)
    if decision_content is not None:
        write(graphs / "decision.yaml", decision_content)
    return graphs


def command(kind, folder, content):
    """(a2sn arguments, path of the broken file) for one case in its own ``folder``."""
    plot = lambda graphs: ["plot", "--graphs", str(graphs), "--events", "11-22", "--out", str(folder / "fig")]
    if kind == "graph":
        graphs = graph_dir(folder, content)
        return plot(graphs), str(graphs / "coffee.yaml") if content is not None else str(graphs)
    if kind == "decision":
        graphs = graph_dir(folder, dump(graph_doc()), content)
        return plot(graphs), str(graphs / "decision.yaml")
    if kind == "confusion":
        path = write(folder / "confusion.yaml", content)
        return ["evaluate", "--master-sequences", write(folder / "master.yaml", MASTER), "--tests", "2",
                "--confusion", path], path
    option, name = {"master": ("--master-sequences", "master.yaml"), "csv": ("--sequences", "sequences.csv")}[kind]
    path = write(folder / name, content)
    return ["build", option, path, "--out", str(folder / "out")], path


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    """Every case run at once (each run is mostly interpreter start-up): case id -> (result, path)."""
    jobs = {}
    for case_id, (kind, _, content, _) in zip(CASE_IDS, CASES):
        jobs[case_id] = command(kind, tmp_path_factory.mktemp(case_id), content)
    with ThreadPoolExecutor(max_workers=4) as pool:
        runs = {case_id: pool.submit(a2sn, *argv) for case_id, (argv, _) in jobs.items()}
        return {case_id: (runs[case_id].result(), jobs[case_id][1]) for case_id in jobs}


def test_the_valid_files_are_accepted(tmp_path):
    graphs = graph_dir(tmp_path, dump(graph_doc()), dump(DECISION))
    result = a2sn("plot", "--graphs", str(graphs), "--events", "11-22", "--out", str(tmp_path / "fig"))
    assert result.returncode == 0, result.stderr
    for option, name, content in (("--master-sequences", "m.yaml", MASTER), ("--sequences", "s.csv", CSV)):
        result = a2sn("build", option, write(tmp_path / name, content), "--out", str(tmp_path / ("out_" + name)))
        assert result.returncode == 0, result.stderr
    result = a2sn("evaluate", "--master-sequences", write(tmp_path / "m.yaml", MASTER), "--tests", "2",
                  "--confusion", write(tmp_path / "c.yaml", CONFUSION))
    assert result.returncode == 0, result.stderr


@pytest.mark.parametrize("case_id, text", [(i, c[3]) for i, c in zip(CASE_IDS, CASES)], ids=CASE_IDS)
def test_malformed_file_exits_2_with_one_line_naming_it(results, case_id, text):
    result, path = results[case_id]
    lines = result.stderr.strip().splitlines()
    assert result.returncode == 2, result.stderr
    assert len(lines) == 1, result.stderr
    assert path in lines[0] and text in lines[0], lines[0]
