"""scripts/teach and scripts/demo refuse bad input with one line and exit 1 before starting the
system, leaving an existing graph directory as it was."""
import os
import shutil
import subprocess

import pytest

WORKSPACE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
TEACH, DEMO = (os.path.join(WORKSPACE, "scripts", name) for name in ("teach", "demo"))
SHIPPED_GRAPHS = os.path.join(WORKSPACE, "src", "a2sn", "graphs", "trained")
BAG = os.path.join(WORKSPACE, "test_bags", "static_3cam.bag")


def run(*argv):
    return subprocess.run(list(argv), capture_output=True, text=True, timeout=60)


def one_line(result, text):
    assert result.returncode == 1
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and text in lines[0], result.stderr


@pytest.fixture
def graphs(tmp_path):
    """A graph directory taught before: its files must survive a refused run."""
    out = tmp_path / "graphs"
    shutil.copytree(SHIPPED_GRAPHS, out)
    (out / "sources").mkdir()
    (out / "sources" / "demonstrations.csv").write_text("sequence,action,object,event,start_s,end_s\n")
    return out


def snapshot(path):
    return {os.path.relpath(os.path.join(d, f), path): open(os.path.join(d, f), "rb").read()
            for d, _, files in os.walk(path) for f in files}


@pytest.mark.parametrize("argv, text", [
    ((), "--action must be a name"),
    (("--action", "tea"), "--graphs OUT_DIR is required"),
    (("--action", "tea", "--graphs", "{out}"), "--bag needs at least one demonstration bag"),
    (("--action", "tea", "--graphs", "{out}", "--bag", "/nonexistent/tea.bag"), "file '/nonexistent/tea.bag' not found"),
    (("--action", "tea", "--graphs", "{out}", "--bag", BAG, "/nonexistent/b.bag"), "bag '/nonexistent/b.bag' not found"),
    (("--action", "tea", "--graphs", "{out}", "--bag", BAG, "--base", SHIPPED_GRAPHS),
     "no sources/demonstrations.csv or sources/master_sequences.yaml (not a scripts/teach output)"),
    (("--action", "tea", "--graphs", "{out}", "--bag", BAG, "--models", SHIPPED_GRAPHS), "no recogniser.yaml"),
])
def test_teach_refuses_with_one_line(graphs, argv, text):
    before = snapshot(graphs)
    one_line(run(TEACH, *(a.format(out=graphs) for a in argv)), text)
    assert snapshot(graphs) == before


def test_demo_refuses_a_graphs_dir_missing_its_decision_file(tmp_path):
    (tmp_path / "coffee.yaml").write_text(open(os.path.join(SHIPPED_GRAPHS, "coffee.yaml")).read())
    one_line(run(DEMO, "--bag", BAG, "--graphs", str(tmp_path)), "no decision.yaml")
