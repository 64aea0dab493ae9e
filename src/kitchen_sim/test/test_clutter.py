"""Crowded tables (kitchen_sim --task clutter) and their mOSD-format labelled scenes."""
import json

import numpy as np
import pytest

from kitchen_sim.clutter import clutter_count
from kitchen_sim.config import DEFAULT_KITCHEN, ConfigError
from kitchen_sim.scene import Kitchen
from kitchen_sim.segmentation_dataset import make_dataset, parse_count_range
from kitchen_sim.simulator import Simulator
from kitchen_sim.tasks import build_timeline


def footprint_corners(obj, pose):
    corners = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]) * obj.size / 2
    return pose.apply(corners)[:, :2]


def separating_gap(a, b):
    """Largest gap between two convex footprints over their edge normals (< 0: they overlap)."""
    gap = -np.inf
    for poly in (a, b):
        for k in range(4):
            edge = poly[(k + 1) % 4] - poly[k]
            normal = np.array([-edge[1], edge[0]]) / np.linalg.norm(edge)
            pa, pb = a @ normal, b @ normal
            gap = max(gap, pb.min() - pa.max(), pa.min() - pb.max())
    return gap


@pytest.fixture(scope='module')
def scene():
    kitchen = Kitchen(DEFAULT_KITCHEN)
    timeline = build_timeline(kitchen, 'clutter', seed=3, objects=['15'])
    return kitchen, timeline.state(0.0)


def on_table(kitchen, pose):
    return (abs(pose.t[0]) < kitchen.table_size[0] / 2 and abs(pose.t[1]) < kitchen.table_size[1] / 2
            and pose.t[2] > kitchen.table_height)


def test_a_clutter_scene_holds_the_kitchen_objects_and_generic_ones(scene):
    kitchen, state = scene
    placed = [name for name, pose in state.objects.items() if on_table(kitchen, pose)]
    assert len(placed) == 15
    generic = [name for name in placed if kitchen.by_name[name].shelf is None]
    assert len(generic) == 15 - 11                      # all eleven of the kitchen, then generic ones
    assert {kitchen.by_name[n].shape for n in generic} <= {'box', 'cylinder'}
    assert len({obj.label for obj in kitchen.objects}) == len(kitchen.objects)
    assert state.hand is None and len(state.events) == 7   # the A2SN objects present, nobody there


def test_objects_touch_in_groups_some_stacked_none_overlap(scene):
    kitchen, state = scene
    placed = [n for n, pose in state.objects.items() if on_table(kitchen, pose)]
    standing = [n for n in placed if np.isclose(state.objects[n].t[2] - kitchen.by_name[n].size[2] / 2,
                                                  kitchen.table_height)]
    stacked = [n for n in placed if n not in standing]
    assert 1 <= len(stacked) <= 2
    touching = 0
    for i, a in enumerate(standing):
        fa = footprint_corners(kitchen.by_name[a], state.objects[a])
        gaps = [separating_gap(fa, footprint_corners(kitchen.by_name[b], state.objects[b])) for b in standing if b != a]
        assert min(gaps) > -1e-6                          # never inside each other
        touching += min(gaps) < 1e-6
    assert touching >= 0.8 * len(standing)                # nearly every object touches a neighbour
    for name in stacked:
        pose = state.objects[name]
        base = [b for b in standing if np.hypot(*(state.objects[b].t[:2] - pose.t[:2])) < 1e-9]
        assert len(base) == 1
        below = kitchen.by_name[base[0]]
        assert pose.t[2] - kitchen.by_name[name].size[2] / 2 == pytest.approx(state.objects[base[0]].t[2] + below.size[2] / 2)


def test_poses_and_choice_follow_the_seed():
    first = build_timeline(Kitchen(DEFAULT_KITCHEN), 'clutter', seed=8, objects=14).state(0.0).objects
    again = build_timeline(Kitchen(DEFAULT_KITCHEN), 'clutter', seed=8, objects=14).state(0.0).objects
    other = build_timeline(Kitchen(DEFAULT_KITCHEN), 'clutter', seed=9, objects=14).state(0.0).objects
    assert first.keys() == again.keys()
    assert all(np.allclose(first[n].t, again[n].t) for n in first)
    assert first.keys() != other.keys() or not all(np.allclose(first[n].t, other[n].t) for n in first)


@pytest.mark.parametrize('objects, message', [(['a few'], 'number of objects'), (0, 'at least one'),
                                              (40, 'at most 20')])
def test_a_clutter_count_names_what_is_wrong(objects, message):
    with pytest.raises(ConfigError, match=message):
        build_timeline(Kitchen(DEFAULT_KITCHEN), 'clutter', seed=1, objects=objects)


def test_clutter_count_and_range_parsing():
    assert clutter_count(None) == 14 and clutter_count(['12']) == 12 and clutter_count(16) == 16
    assert parse_count_range('12-16') == (12, 16) and parse_count_range('13') == (13, 13)


def read_pcd(path):
    with open(path, 'rb') as f:
        header = {}
        while True:
            key, _, value = f.readline().decode().strip().partition(' ')
            header[key] = value
            if key == 'DATA':
                break
        fields = header['FIELDS'].split()
        width, height = int(header['WIDTH']), int(header['HEIGHT'])
        dtype = [(name, '<u4' if name in ('rgb', 'label') else '<f4') for name in fields]
        return fields, np.frombuffer(f.read(), dtype=dtype).reshape(height, width)


def test_a_small_clutter_scene_renders_with_labels_that_match_its_objects(tmp_path):
    scenes, labelled = make_dataset(str(tmp_path), [5], counts=(12, 12), camera_count=1, log=lambda m: None)
    assert scenes == 1
    fields, data = read_pcd(str(tmp_path / 'clutter_seed00005_cam1.pcd'))
    record = json.loads((tmp_path / 'clutter_seed00005_cam1.json').read_text())
    assert fields == ['x', 'y', 'z', 'rgb', 'label'] and data.shape == (424, 512)
    labels = data['label']
    ids = sorted(int(i) for i in np.unique(labels[labels >= 20]) // 10)
    assert ids == sorted(o['id'] for o in record['objects']) and len(ids) == labelled >= 10
    assert np.count_nonzero(labels == 1) > 10000                      # the table
    # Each object's labelled points lie within its true box around the recorded centre.
    sim = Simulator(5, 'clutter', camera_count=1, objects=12)
    for obj in record['objects']:
        mask = (labels == 10 * obj['id']) & np.isfinite(data['z'])
        assert np.count_nonzero(mask) == obj['points']
        points = np.stack([data['x'][mask], data['y'][mask], data['z'][mask]], axis=1)
        model = sim.kitchen.by_name[obj['name']]
        reach = np.linalg.norm(model.size) / 2 + 0.03           # the half diagonal and depth noise
        assert np.percentile(np.linalg.norm(points - obj['centre'], axis=1), 95) < reach
    # Points outside the table volume are cut, as the kitchen's crop box does.
    world_z = (sim.cameras[0].optical_pose.apply(np.stack([data['x'], data['y'], data['z']], -1).reshape(-1, 3))[:, 2])
    assert np.nanmin(world_z) > sim.kitchen.table_height - 0.06


def test_merged_views_are_one_world_frame_cloud_labelled_on_every_view(tmp_path):
    make_dataset(str(tmp_path), [5], counts=(12, 12), camera_count=2, merged=True, log=lambda m: None)
    fields, data = read_pcd(str(tmp_path / 'merged' / 'clutter_seed00005_merged.pcd'))
    record = json.loads((tmp_path / 'merged' / 'clutter_seed00005_merged.json').read_text())
    assert fields == ['x', 'y', 'z', 'rgb', 'label'] and data.shape[0] == 1 and record['frame'] == 'world'
    views = [read_pcd(str(tmp_path / ('clutter_seed00005_cam%d.pcd' % k)))[1] for k in (1, 2)]
    assert data.shape[1] == sum(np.count_nonzero(np.isfinite(v['z'])) for v in views)   # every view's points
    labels = data['label'][0]
    points = np.stack([data['x'][0], data['y'][0], data['z'][0]], axis=1)
    assert np.isfinite(points).all()
    sim = Simulator(5, 'clutter', camera_count=2, objects=12)
    assert points[:, 2].min() > sim.kitchen.table_height - 0.06                       # the crop, in the world frame
    assert sorted(int(i) for i in np.unique(labels[labels >= 20]) // 10) == sorted(o['id'] for o in record['objects'])
    for obj in record['objects']:
        mask = labels == 10 * obj['id']
        assert np.count_nonzero(mask) == obj['points'] and obj['cameras']
        # Labelled on each view that has its points, seen by the rule or not: at least as many as any one view.
        assert obj['points'] >= max(np.count_nonzero(v['label'] == 10 * obj['id']) for v in views)
        reach = np.linalg.norm(sim.kitchen.by_name[obj['name']].size) / 2 + 0.03
        assert np.percentile(np.linalg.norm(points[mask] - obj['centre'], axis=1), 95) < reach
