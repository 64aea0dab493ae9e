"""Crowded tables: N objects standing touching in rows and blocks, some stacked, at random poses.

The kitchen's own objects come first (a random choice of them for a small N, all of them
from their number on), then generic boxes and cans of ``config/clutter_objects.yaml``; the
kitchen objects not chosen stay on their shelves and nobody is there. Inside a group the
objects' ground-truth boxes touch along the row (no gap); groups keep clear of each other by
their footprint circles only, so neighbouring groups may touch too. A stacked object stands
centred on a box whose top it fits on.
"""
import os

import numpy as np

from .config import CONFIG_DIR, ConfigError, load_yaml
from .geometry import Pose, rot_z

CLUTTER_OBJECTS = os.path.join(CONFIG_DIR, 'clutter_objects.yaml')
DEFAULT_COUNT = 14
ROW_LENGTH = (2, 4)         # objects per row of a group
BLOCK_CHANCE = 0.35         # a group of two touching rows instead of one
STACKS = (1, 2)             # objects standing on another (when one fits on a box)
PLACE_TRIES = 400           # random positions tried for one group
LAYOUT_TRIES = 60           # fresh layouts when a group finds no room


def clutter_count(objects):
    """The number of objects of a clutter scene from --objects (None, an int or ['14'])."""
    if objects is None:
        return DEFAULT_COUNT
    text = objects if isinstance(objects, (int, str)) else (objects[0] if len(objects) == 1 else ','.join(objects))
    try:
        count = int(text)
    except ValueError:
        raise ConfigError('--objects of a clutter scene is a number of objects, got %r' % (text,)) from None
    if count < 1:
        raise ConfigError('a clutter scene needs at least one object, got %d' % count)
    return count


def choose_objects(kitchen, rng, count):
    """Names of the count objects on the table; adds the generic ones it needs to the kitchen."""
    own = [obj.name for obj in kitchen.objects if obj.shelf is not None]
    if count <= len(own):
        return [str(name) for name in rng.choice(own, count, replace=False)]
    generic = [name for name, _ in load_yaml(CLUTTER_OBJECTS).items('objects')]
    if count > len(own) + len(generic):
        raise ConfigError('a clutter scene holds at most %d objects (%d of %s and %d of %s), not %d'
                          % (len(own) + len(generic), len(own), kitchen.path, len(generic), CLUTTER_OBJECTS, count))
    extra = [str(name) for name in rng.choice(generic, count - len(own), replace=False)]
    kitchen.add_table_objects(CLUTTER_OBJECTS, extra)
    return own + extra


def clutter_layout(kitchen, names, rng):
    """{name: world Pose} of the named objects crowded on the static region of the table."""
    for _ in range(LAYOUT_TRIES):
        poses = _try_layout(kitchen, names, rng)
        if poses is not None:
            return poses
    raise ConfigError('%s: %d objects do not fit in placement.static_region' % (kitchen.path, len(names)))


def _fits_on(top, base):
    """The yaw of top relative to base that keeps its footprint on base's top face, None if none does."""
    if base.shape != 'box':
        return None
    for yaw in (0.0, np.pi / 2):
        along, across = (top.size[0], top.size[1]) if yaw == 0.0 else (top.size[1], top.size[0])
        if along <= base.size[0] and across <= base.size[1]:
            return yaw
    return None


def _stacks(kitchen, names, rng):
    """[(top, base, relative yaw)]: a few objects put on boxes they fit on."""
    wanted = int(rng.integers(STACKS[0], STACKS[1] + 1))
    used, pairs = set(), []
    for top in names:
        if len(pairs) == wanted:
            break
        for base in names:
            yaw = _fits_on(kitchen.by_name[top], kitchen.by_name[base])
            if base != top and top not in used and base not in used and yaw is not None:
                pairs.append((top, base, yaw))
                used.update((top, base))
                break
    return pairs


def _groups(names, rng):
    """The standing objects split into rows of ROW_LENGTH, some pairs of rows forming blocks."""
    groups, k = [], 0
    while k < len(names):
        block = rng.random() < BLOCK_CHANCE and len(names) - k >= 4
        n = 4 if block else min(int(rng.integers(ROW_LENGTH[0], ROW_LENGTH[1] + 1)), len(names) - k)
        members = names[k:k + n]
        groups.append([members[:2], members[2:]] if block else [members])
        k += n
    return groups


def _group_offsets(kitchen, rows, rng):
    """{name: (x, y, yaw)} in the group's frame: each row along x, its objects' boxes touching, rows side by side."""
    offsets, y = {}, 0.0
    for r, row in enumerate(rows):
        quarters = rng.integers(0, 4, len(row))          # each object turned by a multiple of 90 deg
        along = [kitchen.by_name[n].size[q % 2] for n, q in zip(row, quarters)]
        across = [kitchen.by_name[n].size[1 - q % 2] for n, q in zip(row, quarters)]
        if r:
            y += max(across) / 2
        x = -sum(along) / 2
        for name, quarter, length in zip(row, quarters, along):
            offsets[name] = (x + length / 2, y, quarter * np.pi / 2)
            x += length
        y += max(across) / 2
    shift = y / 2 if len(rows) > 1 else 0.0
    return {name: (x, oy - shift, yaw) for name, (x, oy, yaw) in offsets.items()}


def _place_group(kitchen, offsets, placed, rng):
    """World poses of one group at a random free position and yaw, None when none is found."""
    x0, x1, y0, y1 = kitchen.static_region
    for _ in range(PLACE_TRIES):
        turn = rng.uniform(-np.pi, np.pi)
        centre = rng.uniform([x0, y0], [x1, y1])
        c, s = np.cos(turn), np.sin(turn)
        poses, ok = {}, True
        for name, (x, y, yaw) in offsets.items():
            obj = kitchen.by_name[name]
            xy = centre + [c * x - s * y, s * x + c * y]
            r = obj.footprint_radius
            ok = (x0 + r <= xy[0] <= x1 - r and y0 + r <= xy[1] <= y1 - r and
                  all(np.hypot(*(xy - other)) >= r + radius for other, radius in placed))
            if not ok:
                break
            poses[name] = kitchen.resting_pose(obj, xy[0], xy[1], turn + yaw, kitchen.table_height)
        if ok:
            return poses
    return None


def _try_layout(kitchen, names, rng):
    order = [str(name) for name in rng.permutation(names)]
    stacks = _stacks(kitchen, order, rng)
    on_top = {top for top, _, _ in stacks}
    poses, placed = {}, []
    for rows in _groups([n for n in order if n not in on_top], rng):
        group = _place_group(kitchen, _group_offsets(kitchen, rows, rng), placed, rng)
        if group is None:
            return None
        poses.update(group)
        placed.extend((pose.t[:2], kitchen.by_name[name].footprint_radius) for name, pose in group.items())
    for top, base, yaw in stacks:
        below, obj = poses[base], kitchen.by_name[top]
        z = below.t[2] + kitchen.by_name[base].size[2] / 2 + obj.size[2] / 2
        poses[top] = Pose(below.R @ rot_z(yaw), [below.t[0], below.t[1], z])
    return poses
