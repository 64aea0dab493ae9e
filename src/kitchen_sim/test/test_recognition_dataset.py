"""Unit tests of the recognition dataset writer (kitchen_sim.recognition_dataset) without rendering."""
import argparse
import os
import types

import numpy as np
import pytest
import yaml

from kitchen_sim import recognition_dataset as dataset


def test_parse_seeds_accepts_a_range_and_a_list():
    assert dataset.parse_seeds('3:6') == [3, 4, 5]
    assert dataset.parse_seeds('1,5,9') == [1, 5, 9]


def test_parse_seeds_rejects_garbage():
    with pytest.raises(argparse.ArgumentTypeError):
        dataset.parse_seeds('a:b')


def test_write_pcd_keeps_the_grid_nan_and_packed_colour(tmp_path):
    points = np.zeros((2, 3, 3), np.float32)
    points[0, 1] = np.nan
    points[1, 2] = (0.1, -0.2, 1.5)
    bgr = np.zeros((2, 3, 3), np.uint8)
    bgr[1, 2] = (10, 20, 30)
    path = tmp_path / 'view.pcd'
    dataset.write_pcd(str(path), points, bgr)
    raw = path.read_bytes()
    header, body = raw.split(b'DATA binary\n')
    assert b'WIDTH 3\nHEIGHT 2\n' in header and b'FIELDS x y z rgb' in header
    data = np.frombuffer(body, dtype=[('x', '<f4'), ('y', '<f4'), ('z', '<f4'), ('rgb', '<u4')]).reshape(2, 3)
    assert np.isnan(data['x'][0, 1])
    assert data['z'][1, 2] == pytest.approx(1.5)
    assert data['rgb'][1, 2] == (30 << 16) | (20 << 8) | 10


def test_scene_cameras_moves_cameras_and_overrides_colour_noise(tmp_path):
    source = tmp_path / 'cameras.yaml'
    source.write_text(yaml.safe_dump({'cameras': [{'name': 'cam1', 'position': [0, 0, 2], 'look_at': [1, 0, 0]}],
                                      'noise': {'colour': {'sigma': 3.0}}}))
    path = dataset.scene_cameras(str(source), np.random.default_rng(0), 0.1, {'sigma': 8.0})
    try:
        config = yaml.safe_load(open(path))
    finally:
        os.remove(path)
    assert config['noise']['colour']['sigma'] == 8.0
    moved = np.array(config['cameras'][0]['position']) - [0, 0, 2]
    assert np.all(np.abs(moved) <= 0.1) and np.any(moved != 0)


def test_view_record_keeps_labelled_pixels_with_depth_only():
    depth = np.ones((4, 5), np.float32)
    depth[0, 0] = np.nan
    points = np.dstack([depth, depth, depth])
    label = np.zeros((4, 5), np.uint8)
    label[0, :2] = 3          # object 3: one pixel without depth
    label[2:, 2:] = 7         # object 7: six pixels
    view = types.SimpleNamespace(points=points, label=label)
    camera = types.SimpleNamespace(name='cam1', optical_pose=types.SimpleNamespace(R=np.eye(3)))
    truth = types.SimpleNamespace(objects=[
        types.SimpleNamespace(name='mug', label=3, category='cylinder', visibility={'cam1': 0.8}),
        types.SimpleNamespace(name='pascual', label=7, category='box', visibility={'cam1': 1.0})])
    record = dataset.view_record(camera, view, truth, min_pixels=1)
    assert record['up'] == [0.0, 0.0, 1.0]
    assert [o['label'] for o in record['objects']] == ['mug', 'pascual']
    assert record['objects'][0]['indices'] == [1]
    assert [o['label'] for o in dataset.view_record(camera, view, truth, min_pixels=2)['objects']] == ['pascual']
