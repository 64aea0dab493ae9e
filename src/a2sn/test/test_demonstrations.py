"""a2sn demonstrations: ObjectArray bags -> labelled sequences by the node's own event extraction.

The bags are written here (kitchen_msgs from the built workspace: source devel/setup.bash).
"""
import os

import pytest

from conftest import PACKAGE
from test_cli import a2sn, check_error
from a2sn.action_recogniser import ActionRecogniser
from a2sn.demonstrations import demonstration_objects, node_params, record_demonstrations
from a2sn.events import extractor_from_params
from a2sn.graph import A2SNGraph
from a2sn.message_check import input_check_from_params
from a2sn.objects import KitchenObjects
from a2sn.sequences import load_labelled_sequences, read_labelled_csv

rosbag = pytest.importorskip("rosbag")
kitchen_msgs = pytest.importorskip("kitchen_msgs.msg")
import rospy  # noqa: E402  (with rosbag: Debian's python3-rospy)

TABLE_Z = 0.90  # config/events.yaml's support_z


def frame(t, objects):
    """ObjectArray at t s: objects = [(label, x, y, lifted_m)], 10 cm boxes on the table unless lifted."""
    msg = kitchen_msgs.ObjectArray()
    msg.header.stamp = rospy.Time.from_sec(100.0 + t)
    msg.header.frame_id = "world"
    for label, x, y, lift in objects:
        o = kitchen_msgs.Object(label=label, label_confidence=0.9)
        o.pose.position.x, o.pose.position.y, o.pose.position.z = x, y, TABLE_Z + 0.05 + lift
        o.pose.orientation.w = 1.0
        o.dimensions.x = o.dimensions.y = o.dimensions.z = 0.1
        msg.objects.append(o)
    return msg


def demonstration_frames():
    """A tea box brought in, a mug (nescafe-labelled coffee too) then, the box lifted and put back,
    a hand ('unknown') over the table, the mug gone for longer than lost_s."""
    frames = []
    for k in range(40):
        t = 0.5 * k
        objects = []
        if k >= 2:
            objects.append(("teabox", 0.1 + (0.1 if 14 <= k < 20 else 0.0), 0.0, 0.08 if 14 <= k < 20 else 0.0))
        if 6 <= k < 24:
            objects.append(("mug", -0.2, 0.1, 0.0))
        if 8 <= k < 30 and k != 12:  # one missed frame: no gap in the event
            objects.append(("nescafe", 0.3, -0.1, 0.0))
        if k % 3 == 0:
            objects.append(("unknown", 0.0, 0.0, 0.3))
        frames.append(frame(t, objects))
    return frames


def write_bag(path, frames, topic="/kitchen/objects"):
    with rosbag.Bag(str(path), "w") as bag:
        for msg in frames:
            bag.write(topic, msg, msg.header.stamp)
    return str(path)


def node_events_per_frame(frames, objects, params):
    """What the node does with each frame: its input check, then its recogniser's observe."""
    check = input_check_from_params(params)
    graphs = [A2SNGraph.from_sequences([[objects[objects.names[0]].PRESENT]], "any", objects.names)]
    recogniser = ActionRecogniser(graphs, extractor_from_params(objects, params), 5.0, 10.0, 0.9, 1.0)
    out = []
    for msg in frames:
        verdict = check.check_message(msg)
        out.append((msg.header.stamp.to_sec() - 100.0, recogniser.observe(msg.header.stamp.to_sec(),
                                                                          verdict.observations)))
    return out


def active_at(intervals, t, last):
    return sorted(e for e, start, end in intervals if start <= t < end or (t == last and end == last))


def test_demonstration_events_equal_the_nodes(tmp_path):
    params = dict(node_params(config_dir=os.path.join(PACKAGE, "config")), confirm_frames=4, min_confidence=0.6)
    frames = demonstration_frames()
    out = str(tmp_path / "tea.csv")
    record_demonstrations([write_bag(tmp_path / "tea_1.bag", frames)], "tea", "/kitchen/objects", out, params=params)
    objects, (sequences,) = load_labelled_sequences(out)
    assert objects.names == ["coffee", "mug", "teabox"]  # nescafe is coffee, the hand no object
    (seq,) = sequences
    assert (seq.name, seq.action) == ("tea_1", "tea")
    node_objects = KitchenObjects(demonstration_objects(frames, params))
    node = node_events_per_frame(frames, node_objects, params)
    assert any(events for _, events in node)
    last = node[-1][0]
    for t, events in node:
        expected = sorted(objects.event_id(node_objects.object_name(e), e % 10) for e in events)
        assert active_at(seq.intervals, t, last) == expected, "at %.1f s" % t
    moving = [iv for iv in seq.intervals if iv.event == objects.event_id("teabox", "moving")]
    assert moving and all(end > start for _, start, end in seq.intervals)


def test_append_keeps_the_earlier_sequences_and_joins_their_objects(tmp_path):
    params = node_params(config_dir=os.path.join(PACKAGE, "config"))
    out = str(tmp_path / "demos.csv")
    record_demonstrations([write_bag(tmp_path / "a.bag", [frame(0.5 * k, [("mug", 0, 0, 0)]) for k in range(6)])],
                          "drink", "/kitchen/objects", out, params=params)
    record_demonstrations([write_bag(tmp_path / "b.bag", [frame(0.5 * k, [("jam", 0, 0, 0)]) for k in range(6)])],
                          "spread", "/kitchen/objects", out, append=True, params=params)
    rows = read_labelled_csv(out)
    assert [(name, action, [r[0] for r in events]) for name, action, _, events in rows] == [
        ("a", "drink", ["mug"]), ("b", "spread", ["jam"])]
    with pytest.raises(Exception, match="already in"):
        record_demonstrations([str(tmp_path / "b.bag")], "spread", "/kitchen/objects", out, append=True, params=params)


def test_a_bag_without_the_topic_is_one_line_and_nothing_written(tmp_path):
    bag = write_bag(tmp_path / "other.bag", [frame(0.5 * k, [("mug", 0, 0, 0)]) for k in range(6)], topic="/cam1/objects")
    out = tmp_path / "demos.csv"
    kept = "sequence,action,object,event,start_s,end_s\nx,drink,mug,present,0.000,3.000\n"
    out.write_text(kept)
    result = a2sn("demonstrations", "--bag", bag, "--action", "tea", "--out", str(out), "--append",
                  "--params", str(params_file(tmp_path)))
    check_error(result, 2, "no messages on /kitchen/objects (topics: /cam1/objects)")
    assert out.read_text() == kept


def test_the_tool_writes_the_csv(tmp_path):
    bag = write_bag(tmp_path / "tea_2.bag", demonstration_frames())
    out = tmp_path / "demos.csv"
    result = a2sn("demonstrations", "--bag", bag, "--action", "tea", "--out", str(out),
                  "--params", str(params_file(tmp_path)))
    assert result.returncode == 0, result.stderr
    assert "tea_2" in result.stdout and out.exists()


def params_file(tmp_path):
    import yaml
    path = tmp_path / "params.yaml"
    path.write_text(yaml.safe_dump(node_params(config_dir=os.path.join(PACKAGE, "config"))))
    return path
