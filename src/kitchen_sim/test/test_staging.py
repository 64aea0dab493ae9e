"""Staged scenes for teaching objects: a capture turns one object alone on the table, a static scene
holds only the named objects, and a kitchen file of one's own brings objects and tasks of its own."""
import os

import numpy as np
import pytest

from kitchen_sim.config import CONFIG_DIR, ConfigError
from kitchen_sim.scene import Kitchen
from kitchen_sim.staging import CAPTURE_S
from kitchen_sim.tasks import build_timeline, load_master_sequences

EXAMPLE_KITCHEN = os.path.join(CONFIG_DIR, 'examples', 'breakfast_kitchen.yaml')
EXAMPLE_SEQUENCES = os.path.join(CONFIG_DIR, 'examples', 'breakfast_sequences.yaml')
KITCHEN = Kitchen(EXAMPLE_KITCHEN)


def on_table(kitchen, pose):
    return abs(pose.t[0]) < kitchen.table_size[0] / 2 and abs(pose.t[1]) < kitchen.table_size[1] / 2


def test_a_capture_turns_the_object_alone_on_the_table_and_the_hand_comes_and_goes():
    timeline = build_timeline(KITCHEN, 'capture', seed=4, master_sequences=EXAMPLE_SEQUENCES, objects=['jamjar'])
    assert timeline.duration == pytest.approx(CAPTURE_S)       # the issue allows 30 s of capture
    times = np.arange(0.0, timeline.duration, 0.2)
    yaws, hand_over_table = [], 0
    for t in times:
        state = timeline.state(t)
        assert [name for name, pose in state.objects.items() if on_table(KITCHEN, pose)] == ['jamjar']
        if state.carried is None:
            R = state.objects['jamjar'].R
            assert abs(R[2, 2] - 1) < 1e-9                # standing upright when let go
            yaws.append(np.arctan2(R[1, 0], R[0, 0]))
        hand_over_table += state.hand.t[1] > -KITCHEN.table_size[1] / 2
    assert np.ptp(np.unwrap(yaws)) > np.radians(45)        # seen from several sides
    assert 0.1 < hand_over_table / len(times) < 0.9        # the hand sometimes in view, not always


def test_a_capture_without_object_is_the_hand_over_the_empty_table():
    timeline = build_timeline(KITCHEN, 'capture', seed=5, master_sequences=EXAMPLE_SEQUENCES)
    heights = []
    for t in np.arange(0.0, timeline.duration, 0.25):
        state = timeline.state(t)
        assert not any(on_table(KITCHEN, pose) for pose in state.objects.values())
        heights.append(state.hand.t[2] - KITCHEN.table_height)
    assert min(heights) < 0.1 and np.mean(np.array(heights) > 0) > 0.3


def test_a_static_scene_of_named_objects_leaves_the_others_on_their_shelves():
    timeline = build_timeline(KITCHEN, 'static', seed=6, objects=['teabox', 'jamjar', 'mug'])
    state = timeline.state(0.0)
    assert sorted(n for n, pose in state.objects.items() if on_table(KITCHEN, pose)) == ['jamjar', 'mug', 'teabox']


@pytest.mark.parametrize('task, objects, message', [
    ('static', ['teabox', 'kettle'], "no object 'kettle'"),
    ('capture', ['kettle'], "no object 'kettle' to capture"),
    ('capture', ['teabox', 'mug'], 'one object alone'),
])
def test_staging_names_what_is_wrong(task, objects, message):
    with pytest.raises(ConfigError, match=message):
        build_timeline(KITCHEN, task, seed=1, objects=objects)


def test_the_example_task_uses_the_new_objects_in_the_new_kitchen():
    task_objects, generators = load_master_sequences(EXAMPLE_SEQUENCES)
    assert 'tea' in generators and {'teabox', 'jamjar'} <= set(task_objects.names)
    assert not {'teabox', 'jamjar'} & set(Kitchen(os.path.join(CONFIG_DIR, 'kitchen.yaml')).by_name)
    timeline = build_timeline(KITCHEN, 'tea', seed=2, master_sequences=EXAMPLE_SEQUENCES)
    names = {name for _, name, _, _ in timeline.events}
    assert {'teabox present', 'jamjar moving'} <= names
