"""Nodes refuse to start on a bad file or site parameter (a site's mistake must stop the node
with a clear message, never run a stage on wrong settings): the line naming the
problem is in their log (FATAL) and the stage does not run (it advertises nothing); the
action_recognition node exits non-zero. Each node runs once, against a private rosmaster
on a free port, all cases at the same time; the built workspace must be sourced (rosrun).

The first case, the shipped site file's plane_segmentation section, shows that a stage
with good parameters does advertise, so "advertises nothing" can fail.
"""
import os
import socket
import subprocess
import time
import xmlrpc.client
from concurrent.futures import ThreadPoolExecutor

import pytest
import yaml

WORKSPACE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
SITE_FILE = os.path.join(WORKSPACE, "src", "kitchen_perception", "config", "default.yaml")
SHIPPED_GRAPHS = os.path.join(WORKSPACE, "src", "a2sn", "graphs", "thesis")
DEADLINE_S = 30.0


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def master(tmp_path_factory):
    """ROS environment of a private rosmaster, stopped at the end."""
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port, ROS_IP="127.0.0.1",
               ROS_HOME=str(tmp_path_factory.mktemp("ros_home")))
    process = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    proxy = xmlrpc.client.ServerProxy(env["ROS_MASTER_URI"])
    deadline = time.monotonic() + DEADLINE_S
    while True:
        try:
            proxy.getPid("/test")
            break
        except OSError:
            assert time.monotonic() < deadline, "rosmaster did not start"
            time.sleep(0.1)
    yield env
    process.terminate()
    process.wait(timeout=10)


def site_file(edit=None):
    """The shipped site file's plane_segmentation section, optionally edited."""
    with open(SITE_FILE) as f:
        section = yaml.safe_load(f)["plane_segmentation"]
    if edit:
        edit(section)
    return section


def broken_graphs(folder):
    graphs = folder / "graphs"
    graphs.mkdir()
    with open(os.path.join(SHIPPED_GRAPHS, "coffee.yaml")) as f:
        text = f.read()
    (graphs / "coffee.yaml").write_text(text.replace("action: coffee", "action: coffee\nactoin: tea"))
    return str(graphs), str(graphs / "coffee.yaml")


def broken_model(folder):
    model = folder / "improved"
    model.mkdir()
    (model / "recogniser.yaml").write_text("%YAML:1.0\n---\nformat: kitchen_recognition/recogniser 1\nmethod: 3\n")
    return str(folder), str(model / "recogniser.yaml")


# (case id, nodelet type or "a2sn", private parameters, text the FATAL line must hold; None: starts)
def cases(folder):
    graphs_dir, graph_file = broken_graphs(folder)
    model_dir, manifest = broken_model(folder)
    garbage = folder / "garbage.pcd"
    garbage.write_bytes(b"\xff\x00garbage" * 10)
    plane = "kitchen_perception/PlaneSegmentation"
    return [
        ("site-file-shipped", plane, site_file(), None),
        ("site-file-unknown-key", plane, site_file(lambda s: s.update(max_plane=s.pop("max_planes"))),
         "max_plane: unknown parameter"),
        ("site-file-wrong-type", plane, site_file(lambda s: s.update(max_planes="many")), "max_planes: must be an integer"),
        ("site-file-bool-type", plane, site_file(lambda s: s.update(merge_angle=True)), "merge_angle: must be a number"),
        ("site-file-out-of-range", plane, site_file(lambda s: s.update(distance_tolerance=-1.0)),
         "distance_tolerance: -1.000000 is outside"),
        ("ground-truth-missing", "kitchen_perception/Calibration", {"ground_truth": str(folder / "absent.pcd")},
         str(folder / "absent.pcd") + ": no such PCD file"),
        ("ground-truth-garbage", "kitchen_perception/Calibration", {"ground_truth": str(garbage)},
         str(garbage) + ": not a PCD file"),
        ("recognition-model", "kitchen_recognition/ObjectRecognition", {"model_dir": model_dir},
         manifest + ": 'method' must be a string"),
        ("recognition-unknown-key", "kitchen_recognition/ObjectRecognition", {"model_dri": model_dir},
         "model_dri: unknown parameter"),
        ("a2sn-graph", "a2sn", {"graphs_dir": graphs_dir}, graph_file + ": graph: unknown key 'actoin'"),
        ("a2sn-no-graphs", "a2sn", {"graphs_dir": str(folder / "absent")}, str(folder / "absent") + ": not a directory"),
        ("a2sn-wrong-type", "a2sn", {"graphs_dir": SHIPPED_GRAPHS, "max_objects": "many"},
         "~max_objects must be an integer, got 'many'"),
    ]


def published_under(env, namespace):
    # A proxy per call: one ServerProxy cannot be shared by the cases' threads.
    _, _, topics = xmlrpc.client.ServerProxy(env["ROS_MASTER_URI"]).getPublishedTopics("/test", namespace)
    return [name for name, _ in topics if name.startswith(namespace + "/")]


def run_case(env, folder, case_id, node, params, text):
    """(exit status or None if still running, log text, topics the node advertised)."""
    namespace = "/" + case_id.replace("-", "_")
    subprocess.run(["rosparam", "load", "-", namespace], input=yaml.safe_dump(params), text=True, env=env, check=True)
    log = folder / (case_id + ".log")
    command = (["rosrun", "a2sn", "action_recognition", "__name:=" + namespace[1:]] if node == "a2sn" else
               ["rosrun", "nodelet", "nodelet", "standalone", node, "__name:=" + namespace[1:]])
    with open(log, "w") as out:
        process = subprocess.Popen(command, env=env, stdout=out, stderr=subprocess.STDOUT)
    deadline = time.monotonic() + DEADLINE_S
    try:
        while time.monotonic() < deadline and process.poll() is None:
            if text is None and published_under(env, namespace):
                break
            if text is not None and "FATAL" in log.read_text(errors="replace"):
                if node == "a2sn":  # it must exit: wait for that, within the deadline
                    try:
                        process.wait(timeout=max(0.0, deadline - time.monotonic()))
                    except subprocess.TimeoutExpired:
                        pass
                else:
                    time.sleep(1.0)  # a stage that went on after its FATAL line would advertise now
                break
            time.sleep(0.1)
        return process.poll(), log.read_text(errors="replace"), published_under(env, namespace)
    finally:
        if process.poll() is None:
            process.terminate()
            process.wait(timeout=10)


@pytest.fixture(scope="module")
def results(master, tmp_path_factory):
    env = master
    folder = tmp_path_factory.mktemp("files")
    table = cases(folder)
    with ThreadPoolExecutor(max_workers=len(table)) as pool:
        runs = {c[0]: pool.submit(run_case, env, folder, *c) for c in table}
        return {case_id: (runs[case_id].result(), node, text) for case_id, node, _, text in table}


CASE_IDS = ["site-file-shipped", "site-file-unknown-key", "site-file-wrong-type", "site-file-bool-type",
            "site-file-out-of-range", "ground-truth-missing", "ground-truth-garbage", "recognition-model",
            "recognition-unknown-key", "a2sn-graph", "a2sn-no-graphs", "a2sn-wrong-type"]


def test_the_case_count(tmp_path):
    """README: the number of bad files and parameters the nodes are started with."""
    assert [c[0] for c in cases(tmp_path)] == CASE_IDS


@pytest.mark.parametrize("case_id", CASE_IDS)
def test_node_refuses_to_start_with_the_reason_in_its_log(results, case_id):
    (status, log, topics), node, text = results[case_id]
    if text is None:
        assert topics and "FATAL" not in log, log
        return
    fatal = [line for line in log.splitlines() if "FATAL" in line]
    assert len(fatal) == 1 and text in fatal[0], log
    assert not topics, "the stage runs: %s" % topics
    if node == "a2sn":
        assert status == 2, log
