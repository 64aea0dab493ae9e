"""Labelled object views for training and evaluating kitchen_recognition's recogniser.

Each camera view of a static scene (every kitchen object at a random pose on
the table) becomes an organized PCD (x y z rgb in the camera optical frame,
NaN where the depth is missing) and a JSON file with the world up vector in
that frame and, per object, its name, shape category, visibility and the
indices (row * width + column) of its pixels that have a depth, taken from the
simulator's id buffer. The lighting is drawn per seed (ceiling light
direction, ambient and diffuse levels) on top of the simulator's slow
illumination drift, and the cameras can be moved a little per seed, so two
seed ranges give disjoint poses, lighting and viewpoints.

No ROS here: kitchen_recognition's C++ tools read the files with PCL and
cv::FileStorage, so the recogniser needs no simulator to train on them.
"""
import argparse
import json
import os
import sys
import tempfile

import numpy as np
import yaml

from .config import DEFAULT_CAMERAS, ConfigError
from .render import Shading
from .simulator import Simulator

LIGHTING_STREAM = 7   # rng streams of this tool, beside the simulator's (1..4)
CAMERA_STREAM = 8
TIME_STREAM = 9
ILLUMINATION_PERIOD_S = 40.0   # the simulator's default colour.illumination_period_s


def write_pcd(path, points, bgr, label=None):
    """Binary organized PCD with fields x y z rgb (PCL's packed float rgb), and a uint32 label
    field (mOSD's format) when label (h, w) is given."""
    height, width = points.shape[:2]
    rgb = (bgr[..., 2].astype(np.uint32) << 16) | (bgr[..., 1].astype(np.uint32) << 8) | bgr[..., 0].astype(np.uint32)
    fields = [('x', '<f4'), ('y', '<f4'), ('z', '<f4'), ('rgb', '<u4')] + ([('label', '<u4')] if label is not None else [])
    data = np.empty((height, width), dtype=fields)
    data['x'], data['y'], data['z'] = points[..., 0], points[..., 1], points[..., 2]
    data['rgb'] = rgb
    if label is not None:
        data['label'] = label
    count = len(fields)
    header = ('# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS %s\nSIZE %s\n'
              'TYPE %s\nCOUNT %s\nWIDTH %d\nHEIGHT %d\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA binary\n'
              % (' '.join(name for name, _ in fields), ' '.join(['4'] * count), 'F F F F' + ' U' * (count - 4),
                 ' '.join(['1'] * count), width, height, width * height))
    with open(path, 'wb') as out:
        out.write(header.encode('ascii'))
        out.write(data.tobytes())


def scene_cameras(source, rng, jitter_m, colour_noise):
    """Path of a temporary cameras YAML: positions and look-at points moved by up to jitter_m,
    and the keys of colour_noise (the noise.colour section of cameras.yaml) overridden."""
    with open(source) as f:
        config = yaml.safe_load(f)
    for camera in config['cameras']:
        for key in ('position', 'look_at'):
            camera[key] = [float(v) for v in np.asarray(camera[key], float) + rng.uniform(-jitter_m, jitter_m, 3)]
    config.setdefault('noise', {}).setdefault('colour', {}).update(colour_noise)
    handle, path = tempfile.mkstemp(prefix='kr_cameras_', suffix='.yaml')
    with os.fdopen(handle, 'w') as f:
        yaml.safe_dump(config, f)
    return path


def random_shading(rng):
    """Ceiling light of one scene: direction within ~35 degrees of vertical, ambient and diffuse levels."""
    return Shading(direction=(rng.uniform(-0.7, 0.7), rng.uniform(-0.7, 0.7), 1.0),
                   ambient=rng.uniform(0.3, 0.6), diffuse=rng.uniform(0.45, 0.85))


def view_record(camera, view, truth, min_pixels):
    """JSON-ready description of one camera view: up vector and the objects' pixels."""
    up = camera.optical_pose.R.T @ np.array([0.0, 0.0, 1.0])   # world z in the optical frame
    valid = np.isfinite(view.points[..., 2])
    objects = []
    for obj in truth.objects:
        indices = np.flatnonzero((view.label == obj.label) & valid)
        if len(indices) < min_pixels:
            continue
        objects.append({'label': obj.name, 'category': obj.category,
                        'visibility': round(float(obj.visibility[camera.name]), 4),
                        'indices': [int(i) for i in indices]})
    return {'camera': camera.name, 'width': int(view.points.shape[1]), 'height': int(view.points.shape[0]),
            'up': [float(v) for v in up], 'objects': objects}


def make_dataset(out, seeds, frames_per_seed=1, camera_jitter=0.1, min_pixels=20, colour_noise=None, log=print):
    """Render every seed's static scene and write its views under out/views; returns the view count.

    colour_noise: overrides of the noise.colour parameters of cameras.yaml (sigma, white_balance_drift, ...)."""
    views_dir = os.path.join(out, 'views')
    os.makedirs(views_dir, exist_ok=True)
    count, classes = 0, {}
    for seed in seeds:
        cameras = scene_cameras(DEFAULT_CAMERAS, np.random.default_rng([seed, CAMERA_STREAM]), camera_jitter,
                                colour_noise or {})
        try:
            sim = Simulator(seed, 'static', cameras=cameras)
        finally:
            os.remove(cameras)
        sim.shading = random_shading(np.random.default_rng([seed, LIGHTING_STREAM]))
        classes.update({obj.name: obj.category for obj in sim.kitchen.objects})
        times = np.random.default_rng([seed, TIME_STREAM]).uniform(0.0, ILLUMINATION_PERIOD_S, frames_per_seed)
        for k, t in enumerate(times):
            frame = sim.frame(float(t))
            for camera in sim.cameras:
                view = frame.views[camera.name]
                stem = 'seed%05d_f%02d_%s' % (seed, k, camera.name)
                record = view_record(camera, view, frame.truth, min_pixels)
                record.update({'cloud': stem + '.pcd', 'seed': int(seed), 'time': round(float(t), 3)})
                write_pcd(os.path.join(views_dir, stem + '.pcd'), view.points, view.bgr)
                with open(os.path.join(views_dir, stem + '.json'), 'w') as f:
                    json.dump(record, f, separators=(',', ':'))
                count += 1
        log('seed %d: %d views so far' % (seed, count))
    with open(os.path.join(out, 'dataset.json'), 'w') as f:
        json.dump({'generator': 'kitchen_sim make_recognition_dataset', 'seeds': [int(s) for s in seeds],
                   'frames_per_seed': frames_per_seed, 'camera_jitter_m': camera_jitter,
                   'colour_noise': colour_noise or {}, 'min_pixels': min_pixels, 'views': count,
                   'classes': classes}, f, indent=2)
    return count


def parse_seeds(text):
    """'0:100' (end excluded) or '1,5,9' -> list of ints."""
    try:
        if ':' in text:
            start, end = text.split(':')
            return list(range(int(start), int(end)))
        return [int(s) for s in text.split(',')]
    except ValueError:
        raise argparse.ArgumentTypeError('expected START:END or a comma-separated list, got %r' % text) from None


def dataset_parser(prog, description, out_help, seeds, seeds_note=''):
    """The options every dataset tool of the simulator has: --out and --seeds (default `seeds`)."""
    parser = argparse.ArgumentParser(prog=prog, description=description,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--out', required=True, help=out_help)
    parser.add_argument('--seeds', type=parse_seeds, default=parse_seeds(seeds),
                        help='scene seeds, START:END (END excluded) or a list (default %s%s)' % (seeds, seeds_note))
    return parser


def main(argv=None):
    parser = dataset_parser('make_recognition_dataset', __doc__,
                            'output directory (views/*.pcd, views/*.json, dataset.json)', '0:100')
    parser.add_argument('--frames-per-seed', type=int, default=1,
                        help='frames per scene at different times: new sensor noise and room light (default 1)')
    parser.add_argument('--camera-jitter', type=float, default=0.1,
                        help='move each camera position and look-at point by up to this many metres per seed (default 0.1)')
    parser.add_argument('--min-pixels', type=int, default=20,
                        help='objects with fewer pixels with depth are left out (default 20)')
    parser.add_argument('--colour-sigma', type=float, default=None,
                        help="colour pixel noise (0..255), instead of the cameras.yaml value")
    parser.add_argument('--white-balance-drift', type=float, default=None,
                        help="white balance drift (fraction), instead of the cameras.yaml value")
    parser.add_argument('--illumination-amplitude', type=float, default=None,
                        help="room light variation (fraction), instead of the cameras.yaml value")
    args = parser.parse_args(argv)
    if args.frames_per_seed < 1:
        parser.error('--frames-per-seed must be at least 1')
    colour_noise = {key: value for key, value in (('sigma', args.colour_sigma),
                                                  ('white_balance_drift', args.white_balance_drift),
                                                  ('illumination_amplitude', args.illumination_amplitude))
                    if value is not None}
    try:
        count = make_dataset(args.out, args.seeds, args.frames_per_seed, args.camera_jitter, args.min_pixels,
                             colour_noise, log=lambda message: print('make_recognition_dataset: ' + message, flush=True))
    except (ConfigError, OSError) as error:
        parser.exit(2, 'make_recognition_dataset: %s\n' % error)
    print('make_recognition_dataset: %d views in %s' % (count, args.out))
    return 0


if __name__ == '__main__':
    sys.exit(main())
