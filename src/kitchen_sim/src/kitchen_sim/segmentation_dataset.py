"""Labelled scenes for kitchen_perception's evaluate_segmentation, in mOSD's format.

Every camera view of a clutter (or static) scene becomes an organized PCD (x y z rgb in
the camera's optical frame, NaN where the depth is missing) with mOSD's uint32 ``label``
field: 0 unlabelled, 1 the table, 10 * id for the object of id >= 2 (README_mOSD.md:
object id = label // 10), taken from the simulator's id buffer. So one command,
``evaluate_segmentation --mosd DIR``, scores the simulator's scenes and the real ones.
Beside it a JSON file names the objects and gives each one's true box centre (the
ground-truth pose, the centre of its box standing on the table) in the same optical
frame, which mOSD does not have: evaluate_segmentation measures the centre error with it.

The kitchen's crop box is applied (points outside the volume over the table top are NaN,
as the calibration stage does with config/default.yaml) since the scenes carry no world
transform: the dominant plane is then the table's, as in mOSD. An object gets its label
where the camera sees it by the ground truth's rule (ground_truth.py: 20 % of it and
15 pixels unoccluded); an object hidden more is left unlabelled, as mOSD's annotators
would not see it either.

With ``--merged`` each seed's views are also written as one cloud: every camera's cropped
points moved to the world frame (the cameras' true poses) and concatenated, unorganized,
in ``OUT/merged/``. An object seen by any camera is labelled on all its points, and its
centre is given in the world frame. That is the cloud a user who merged calibrated
cameras hands the segmentation: the objects seen from three sides.
"""
import argparse
import json
import os
import sys

import numpy as np

from .config import ConfigError
from .recognition_dataset import dataset_parser, write_pcd
from .scene import TABLE
from .simulator import Simulator

COUNT_STREAM = 10         # rng stream of the number of objects per seed (beside the simulator's 1..4, 7..9)
TABLE_LABEL = 1
CROP_MARGIN_M = 0.05      # around the table top, and below its surface
CROP_HEIGHT_M = 0.55      # above the table top (default.yaml: 0.85 .. 1.45 m for a 0.90 m table)


def object_label(identifier):
    """mOSD label of object id >= 2."""
    return 10 * identifier


def crop_to_table(kitchen, camera, points):
    """The points (h, w, 3, optical frame) with those outside the volume over the table top NaN."""
    world = camera.optical_pose.apply(points.reshape(-1, 3)).reshape(points.shape)
    half = kitchen.table_size / 2 + CROP_MARGIN_M
    z0 = kitchen.table_height - CROP_MARGIN_M
    inside = ((np.abs(world[..., 0]) <= half[0]) & (np.abs(world[..., 1]) <= half[1])
              & (world[..., 2] >= z0) & (world[..., 2] <= kitchen.table_height + CROP_HEIGHT_M))
    cropped = points.copy()
    cropped[~inside] = np.nan
    return cropped


def object_record(obj, centre, points):
    """The sidecar's record of one labelled object: ``centre`` in the scene's frame, ``points`` labelled."""
    return {'id': int(obj.label + 1), 'name': obj.name, 'category': obj.category,
            'centre': [round(float(v), 5) for v in centre], 'size': [round(float(v), 4) for v in obj.size],
            'points': int(points)}


def scene_labels(camera, view, truth, valid):
    """(label image (h, w) uint32, [object record]) of one view: the objects the camera sees."""
    labels = np.zeros(view.label.shape, np.uint32)
    labels[(view.label == TABLE) & valid] = TABLE_LABEL
    to_optical = camera.world_to_optical()
    objects = []
    for obj in truth.objects:
        mask = (view.label == obj.label) & valid
        if camera.name not in obj.cameras or not mask.any():
            continue
        identifier = obj.label + 1            # mOSD's objects start at id 2
        labels[mask] = object_label(identifier)
        objects.append(dict(object_record(obj, to_optical.apply(obj.pose.t[None])[0], np.count_nonzero(mask)),
                            visibility=round(float(obj.visibility[camera.name]), 4)))
    return labels, objects


def write_scene(out, stem, sim, camera, frame):
    """Writes stem.pcd and stem.json of one camera view; returns the number of objects labelled."""
    view = frame.views[camera.name]
    points = crop_to_table(sim.kitchen, camera, view.points)
    labels, objects = scene_labels(camera, view, frame.truth, np.isfinite(points[..., 2]))
    write_pcd(os.path.join(out, stem + '.pcd'), points, view.bgr, labels)
    with open(os.path.join(out, stem + '.json'), 'w') as f:
        json.dump({'generator': 'kitchen_sim make_segmentation_dataset', 'seed': sim.seed, 'task': sim.task,
                   'camera': camera.name, 'frame': camera.optical_frame, 'objects': objects}, f, indent=1)
    return len(objects)


def merged_scene(sim, frame):
    """(points (n, 3) world, bgr (n, 3), labels (n,), [object record]) of every camera's cropped view together."""
    seen = {obj.label: obj for obj in frame.truth.objects if obj.cameras}
    points, colours, labels = [], [], []
    for camera in sim.cameras:
        view = frame.views[camera.name]
        cropped = crop_to_table(sim.kitchen, camera, view.points)
        valid = np.isfinite(cropped[..., 2])
        label = np.zeros(np.count_nonzero(valid), np.uint32)
        ids = view.label[valid]
        label[ids == TABLE] = TABLE_LABEL
        for obj_label in np.intersect1d(np.unique(ids), list(seen)):
            label[ids == obj_label] = object_label(obj_label + 1)
        points.append(camera.optical_pose.apply(cropped[valid]))
        colours.append(view.bgr[valid])
        labels.append(label)
    labels = np.concatenate(labels)
    objects = []
    for obj in seen.values():
        count = int(np.count_nonzero(labels == object_label(obj.label + 1)))
        if count:   # not an object on a shelf, outside the crop
            objects.append(dict(object_record(obj, obj.pose.t, count), cameras=sorted(obj.cameras)))
    return np.concatenate(points), np.concatenate(colours), labels, objects


def write_merged_scene(out, stem, sim, frame):
    """Writes stem.pcd (unorganized, world frame) and stem.json of a seed's views merged; returns the
    number of objects labelled."""
    points, bgr, labels, objects = merged_scene(sim, frame)
    write_pcd(os.path.join(out, stem + '.pcd'), points[None], bgr[None], labels[None])
    with open(os.path.join(out, stem + '.json'), 'w') as f:
        json.dump({'generator': 'kitchen_sim make_segmentation_dataset --merged', 'seed': sim.seed, 'task': sim.task,
                   'cameras': [camera.name for camera in sim.cameras], 'frame': 'world', 'objects': objects},
                  f, indent=1)
    return len(objects)


def parse_count_range(text):
    """'12-16' (both included) or '14' -> (low, high)."""
    try:
        low, _, high = text.partition('-')
        low, high = int(low), int(high or low)
    except ValueError:
        raise argparse.ArgumentTypeError('expected N or LOW-HIGH, got %r' % text) from None
    if not 1 <= low <= high:
        raise argparse.ArgumentTypeError('expected 1 <= LOW <= HIGH, got %r' % text)
    return low, high


def make_dataset(out, seeds, task='clutter', counts=(12, 16), clean=False, camera_count=None, merged=False, log=print):
    """Renders each seed's scene once and writes every camera view (and with `merged` the views
    together in out/merged); returns (scenes, objects labelled) of the camera views."""
    os.makedirs(out, exist_ok=True)
    if merged:
        os.makedirs(os.path.join(out, 'merged'), exist_ok=True)
    scenes = labelled = 0
    for seed in seeds:
        objects = None
        if task == 'clutter':
            objects = int(np.random.default_rng([seed, COUNT_STREAM]).integers(counts[0], counts[1] + 1))
        sim = Simulator(seed, task, clean=True if clean else None, camera_count=camera_count, objects=objects)
        frame = sim.frame(0.0)
        for camera in sim.cameras:
            labelled += write_scene(out, '%s_seed%05d_%s' % (task, seed, camera.name), sim, camera, frame)
            scenes += 1
        if merged:
            write_merged_scene(os.path.join(out, 'merged'), '%s_seed%05d_merged' % (task, seed), sim, frame)
        log('seed %d: %s objects on the table, %d scenes so far' % (seed, objects or 'all', scenes))
    return scenes, labelled


def main(argv=None):
    parser = dataset_parser('make_segmentation_dataset', __doc__, 'output folder (TASK_seedNNNNN_camN.pcd and .json)',
                            '100:110', ', the held-out ones')
    parser.add_argument('--task', default='clutter', choices=('clutter', 'static'), help='the scene (default clutter)')
    parser.add_argument('--objects', type=parse_count_range, default=(12, 16),
                        help='clutter: objects per scene, N or LOW-HIGH drawn per seed (default 12-16)')
    parser.add_argument('--cameras', type=int, default=None, help='use only the first N cameras')
    parser.add_argument('--clean', action='store_true', help='no sensor noise')
    parser.add_argument('--merged', action='store_true',
                        help='also write each seed\'s views merged in the world frame, unorganized, in OUT/merged')
    args = parser.parse_args(argv)
    try:
        scenes, labelled = make_dataset(
            args.out, args.seeds, args.task, args.objects, args.clean, args.cameras, args.merged,
            log=lambda message: print('make_segmentation_dataset: ' + message, flush=True))
    except (ConfigError, OSError) as error:
        parser.exit(2, 'make_segmentation_dataset: %s\n' % error)
    print('make_segmentation_dataset: %d scenes, %d labelled objects in %s' % (scenes, labelled, args.out))
    return 0


if __name__ == '__main__':
    sys.exit(main())
