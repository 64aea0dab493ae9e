"""Teaching objects without ground truth: capture_object on kitchen_sim bags of one object alone
on the table, train_recogniser --captures with and without --base, and scripts/teach-object.
Bad input (a capture with no object, a bag without camera topics, a base model missing a
file) exits non-zero with one stderr line and writes nothing. Runs the built tools and
kitchen_sim's recorder (one camera, a few frames), no roscore.
"""
import json
import os
import shutil
import subprocess

import pytest

PACKAGE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WORKSPACE = os.path.dirname(os.path.dirname(PACKAGE))
TOOLS = os.path.join(WORKSPACE, "devel", "lib", "kitchen_recognition")
CAPTURE, TRAIN = os.path.join(TOOLS, "capture_object"), os.path.join(TOOLS, "train_recogniser")
TEACH = os.path.join(WORKSPACE, "scripts", "teach-object")

pytestmark = pytest.mark.skipif(not (os.path.exists(CAPTURE) and shutil.which("rosrun")),
                                reason="needs the built workspace, sourced")


def run(*args):
    return subprocess.run([str(a) for a in args], capture_output=True, text=True, timeout=600)


def labels_of(model_dir):
    """The class names of a model's manifest (OpenCV YAML: its %YAML:1.0 header is not PyYAML's)."""
    with open(os.path.join(model_dir, "recogniser.yaml")) as f:
        block = f.read().split("\nlabels:\n")[1].split("\nshapes:")[0]
    return [line.strip()[2:] for line in block.splitlines()]


@pytest.fixture(scope="module")
def bags(tmp_path_factory):
    """One camera, 4 frames: each object alone on the table; the empty table (the reject class's
    capture before the hand comes, 1 frame)."""
    out = tmp_path_factory.mktemp("bags")
    scenes = {"mug": ["--task", "static", "--objects", "mug"], "cereals": ["--task", "static", "--objects", "cereals"],
              "nesquik": ["--task", "static", "--objects", "nesquik"], "empty": ["--task", "capture"]}
    for name, scene in scenes.items():
        result = run("rosrun", "kitchen_sim", "record", *scene, "--seed", 7, "--cameras", 1,
                     "--duration", 0.5 if name == "empty" else 2, "--rate", 2, "--out", out / (name + ".bag"))
        assert result.returncode == 0, result.stderr
    return out


@pytest.fixture(scope="module")
def captures(bags, tmp_path_factory):
    out = tmp_path_factory.mktemp("captures")
    for name in ("mug", "cereals", "nesquik"):
        result = run(CAPTURE, "--name", name, "--bag", bags / (name + ".bag"), "--out", out / name, "--min-views", 3)
        assert result.returncode == 0, result.stderr
        assert "4 camera frames: 4 views" in result.stdout
    return out


def test_each_view_is_the_single_segment_with_the_shape_the_shape_stage_votes_for(captures):
    views = sorted(f for f in os.listdir(captures / "cereals" / "views") if f.endswith(".json"))
    assert len(views) == 4
    with open(captures / "cereals" / "views" / views[0]) as f:
        view = json.load(f)
    (obj,) = view["objects"]
    assert obj["label"] == "cereals" and obj["category"] == "box" and len(obj["indices"]) > 100
    with open(captures / "mug" / "views" / views[0].replace("cereals", "mug")) as f:
        assert json.load(f)["objects"][0]["category"] == "cylinder"


def test_a_base_model_keeps_its_objects_and_the_new_one_is_added(captures, tmp_path):
    first, second = tmp_path / "first", tmp_path / "second"
    result = run(TRAIN, "--captures", captures / "mug", captures / "cereals", "--out", first)
    assert result.returncode == 0, result.stderr
    assert len(os.listdir(first / "training" / "views")) == 2 * 8
    result = run(TRAIN, "--captures", captures / "nesquik", "--base", first, "--out", second)
    assert result.returncode == 0, result.stderr
    assert sorted(labels_of(second)) == ["cereals", "mug", "nesquik"]
    assert len(os.listdir(second / "training" / "views")) == 3 * 8
    # in place: the base is read before it is replaced
    result = run(TRAIN, "--captures", captures / "nesquik", "--base", second, "--out", second)
    assert result.returncode == 0, result.stderr
    assert len(os.listdir(second / "training" / "views")) == 4 * 8
    assert not os.path.exists(str(second) + ".new") and not os.path.exists(str(second) + ".old")


def test_teach_object_captures_and_trains_in_one_step(bags, captures, tmp_path):
    base = tmp_path / "base"
    assert run(TRAIN, "--captures", captures / "mug", captures / "cereals", "--out", base).returncode == 0
    teach = [TEACH, "--name", "nesquik", "--bag", bags / "nesquik.bag", "--base", base, "--models", tmp_path / "out"]
    result = run(*teach)
    one_line_failure(result, "too few views of nesquik (need 20)")  # 4 frames only
    assert not os.path.exists(tmp_path / "out")
    result = run(*teach, "--min-views", 3)
    assert result.returncode == 0, result.stderr
    assert sorted(labels_of(tmp_path / "out")) == ["cereals", "mug", "nesquik"]


def one_line_failure(result, *words):
    lines = result.stderr.strip().splitlines()
    assert result.returncode != 0 and len(lines) == 1, result.stderr
    for word in words:
        assert word in lines[0]


def snapshot(path):
    """Every file under `path` with its bytes and modification time."""
    return {os.path.relpath(os.path.join(d, f), path): (open(os.path.join(d, f), "rb").read(),
                                                        os.stat(os.path.join(d, f)).st_mtime_ns)
            for d, _, files in os.walk(path) for f in files}


def test_a_capture_with_no_object_fails_and_writes_nothing(bags, tmp_path):
    result = run(CAPTURE, "--name", "kettle", "--bag", bags / "empty.bag", "--out", tmp_path / "kettle")
    one_line_failure(result, "too few views of kettle", "1 camera frames: 0 views", "1 without a segment")
    assert not os.path.exists(tmp_path / "kettle")


def test_a_bag_without_camera_topics_fails(tmp_path):
    import rosbag
    from std_msgs.msg import String
    path = str(tmp_path / "chatter.bag")
    with rosbag.Bag(path, "w") as bag:
        bag.write("/chatter", String(data="hello"))
    result = run(CAPTURE, "--name", "mug", "--bag", path, "--out", tmp_path / "mug")
    one_line_failure(result, "chatter.bag", "no /camN/sd/ images")
    assert not os.path.exists(tmp_path / "mug")


def test_an_existing_capture_is_not_overwritten(bags, captures):
    before = sorted(os.listdir(captures / "mug" / "views"))
    result = run(CAPTURE, "--name", "mug", "--bag", bags / "mug.bag", "--out", captures / "mug", "--min-views", 3)
    one_line_failure(result, "exists and is not empty (nothing overwritten)")
    assert sorted(os.listdir(captures / "mug" / "views")) == before


@pytest.mark.parametrize("broken", ["shape.yaml", "recogniser.yaml", "training"])
def test_a_base_model_missing_a_file_fails_and_the_output_stays(captures, tmp_path, broken):
    base, out = tmp_path / "base", tmp_path / "out"
    assert run(TRAIN, "--captures", captures / "mug", captures / "cereals", "--out", base).returncode == 0
    shutil.copytree(base, out)
    before = snapshot(out)
    target = base / broken
    shutil.rmtree(target) if broken == "training" else os.remove(target)
    result = run(TRAIN, "--captures", captures / "nesquik", "--base", base, "--out", out)
    one_line_failure(result, broken)
    assert snapshot(out) == before


def test_teach_object_on_a_capture_with_no_object_leaves_the_model_as_it_was(bags, captures, tmp_path):
    models = tmp_path / "models"
    assert run(TRAIN, "--captures", captures / "mug", captures / "cereals", "--out", models).returncode == 0
    before = snapshot(models)
    result = run(TEACH, "--name", "kettle", "--bag", bags / "empty.bag", "--base", models, "--models", models)
    one_line_failure(result, "too few views of kettle")
    assert snapshot(models) == before
