"""scripts/teach and scripts/demo refuse bad input with one line and exit 1 before starting the
system, leaving an existing graph directory as it was: bad options, a bag that is not a camera
recording, a recognition model that does not load."""
import os
import shutil
import subprocess

import pytest

WORKSPACE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
TEACH, DEMO = (os.path.join(WORKSPACE, "scripts", name) for name in ("teach", "demo"))
SHIPPED_GRAPHS = os.path.join(WORKSPACE, "src", "a2sn", "graphs", "trained")
SHIPPED_MODEL = os.path.join(WORKSPACE, "src", "kitchen_recognition", "models", "improved")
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
    (("--action", "tea", "--graphs", "{out}", "--bag", BAG, "--models", SHIPPED_GRAPHS),
     "--models: no recogniser model in %s (recogniser.yaml is missing)" % SHIPPED_GRAPHS),
    (("--action", "tea", "--graphs", "{out}", "--bag", BAG, "--models", "{broken_model}"),
     "--models: {broken_model}/shape.yaml is missing or unreadable"),
    (("--action", "tea", "--graphs", "{out}", "--bag", BAG, "{chatter}"),
     "bag '{chatter}' has no camera topics (/camN/sd/image_depth/compressed or /camN/sd/points)"),
])
def test_teach_refuses_with_one_line(graphs, broken_model, chatter_bag, argv, text):
    paths = dict(out=graphs, broken_model=broken_model, chatter=chatter_bag)
    before = snapshot(graphs)
    one_line(run(TEACH, *(a.format(**paths) for a in argv)), text.format(**paths))
    assert snapshot(graphs) == before


@pytest.fixture
def broken_model(tmp_path):
    """A recognition model whose training stopped half way: its shape model is missing."""
    model = tmp_path / "model"
    shutil.copytree(SHIPPED_MODEL, model)
    os.remove(model / "shape.yaml")
    return model


@pytest.fixture
def chatter_bag(tmp_path):
    """A bag with no camera in it."""
    import rosbag
    from std_msgs.msg import String
    path = str(tmp_path / "chatter.bag")
    with rosbag.Bag(path, "w") as bag:
        bag.write("/chatter", String(data="hello"))
    return path


def test_demo_refuses_a_graphs_dir_missing_its_decision_file(tmp_path):
    (tmp_path / "coffee.yaml").write_text(open(os.path.join(SHIPPED_GRAPHS, "coffee.yaml")).read())
    one_line(run(DEMO, "--bag", BAG, "--graphs", str(tmp_path)), "no decision.yaml")


def test_demo_refuses_a_model_missing_a_file(graphs, broken_model):
    one_line(run(DEMO, "--bag", BAG, "--graphs", str(graphs), "--models", str(broken_model)),
             "--models: %s/shape.yaml is missing or unreadable" % broken_model)


def test_teach_refuses_demonstrations_naming_an_object_the_cameras_model_never_reports(graphs):
    """OUT_DIR taught before with a model that knew a jam jar, taught again with the shipped model."""
    (graphs / "sources" / "demonstrations.csv").write_text(
        "sequence,action,object,event,start_s,end_s\njam_1,toast,mug,present,0,20\njam_1,toast,jamjar,present,3,20\n")
    before = snapshot(graphs)
    one_line(run(TEACH, "--action", "tea", "--graphs", str(graphs), "--bag", BAG),
             "sequence jam_1 names object 'jamjar', which the recogniser model")
    assert snapshot(graphs) == before
