"""Command line of ``render``: PNGs of every camera's colour and depth view and a top view."""
import argparse
import os
import sys

import cv2
import numpy as np

from .config import DEFAULT_CAMERAS, DEFAULT_KITCHEN, ConfigError
from .simulator import Simulator


def add_scene_arguments(parser):
    """Options shared by render, bench_render, record and sim_node."""
    parser.add_argument('--seed', type=int, default=0, help='scene seed: everything random derives from it')
    parser.add_argument('--task', default='static',
                        help="static, clutter, sequence, capture or an action of the master sequences (coffee, cereals, cacao)")
    parser.add_argument('--kitchen', default=DEFAULT_KITCHEN, help='kitchen YAML (default: config/kitchen.yaml)')
    parser.add_argument('--camera-config', default=DEFAULT_CAMERAS, help='cameras YAML (default: config/cameras.yaml)')
    parser.add_argument('--master-sequences', default=None, help='A2SN master sequences YAML (default: the a2sn package\'s)')
    parser.add_argument('--cameras', type=int, default=None, help='use only the first N cameras')
    parser.add_argument('--count', type=int, default=3, help='number of actions of a sequence task')
    parser.add_argument('--clean', action='store_true', help='no sensor noise')
    parser.add_argument('--object', default=None,
                        help='capture: the object alone on the table, turned by the hand (default: no object, '
                             'the hand alone over the empty table: the reject class)')
    parser.add_argument('--objects', default=None,
                        help='static: the objects on the table, A,B,... (default: all); clutter: their number (default 14)')


def staged_objects(args):
    """The object names of --object (capture) or --objects (static), None when not given."""
    if args.object is not None and args.objects is not None:
        raise ConfigError('give --object (capture) or --objects (static), not both')
    if args.object is not None:
        if args.task != 'capture':
            raise ConfigError('--object is for --task capture')
        return [args.object]
    if args.objects is not None:
        if args.task not in ('static', 'clutter'):
            raise ConfigError('--objects is for --task static or clutter')
        names = [name.strip() for name in args.objects.split(',') if name.strip()]
        if not names:
            raise ConfigError('--objects names no object')
        return names
    return None


def simulator_from(args):
    return Simulator(args.seed, args.task, args.kitchen, args.camera_config, args.master_sequences,
                     clean=True if args.clean else None, camera_count=args.cameras, sequence_count=args.count,
                     objects=staged_objects(args))


def depth_colour(depth, near=1.2, far=3.6):
    """Depth (m, NaN) -> bgr8 false colour, black where there is no return."""
    scaled = np.clip((np.nan_to_num(depth, nan=far) - near) / (far - near), 0, 1)
    img = cv2.applyColorMap((255 * (1 - scaled)).astype(np.uint8), cv2.COLORMAP_TURBO)
    img[np.isnan(depth)] = 0
    return img


def top_view(sim, frame, path):
    """World top view: table, sink, hob, shelves, cameras, ground-truth boxes, the hand."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon, Rectangle

    k = sim.kitchen
    fig, ax = plt.subplots(figsize=(11, 6.5))
    sx, sy = k.table_size
    ax.add_patch(Rectangle((-sx / 2, -sy / 2), sx, sy, fc=k.table_colour, ec='k'))
    for region, colour in ((k.sink, k.sink['colour']), (k.hob, k.hob['colour'])):
        (cx, cy), (w, h) = region['centre'], region['size']
        ax.add_patch(Rectangle((cx - w / 2, cy - h / 2), w, h, fc=colour, ec='k'))
    for shelf in k.shelves.values():
        (cx, cy), (w, h) = shelf.centre, shelf.size
        ax.add_patch(Rectangle((cx - w / 2, cy - h / 2), w, h, fc=shelf.colour, ec='k', alpha=0.6))
    ax.axhline(k.wall_y, color='0.4', lw=3)
    for obj in frame.truth.objects:
        corners = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]) * obj.size / 2
        pts = obj.pose.apply(corners)[:, :2]
        colour = k.by_name[obj.name].parts[0].material.colour
        ax.add_patch(Polygon(pts, closed=True, fc=colour, ec='r' if obj.cameras else 'k', lw=1.5))
        ax.annotate('%s\n%s' % (obj.name, ','.join(c[-1] for c in obj.cameras) or '-'), obj.pose.t[:2],
                    fontsize=6, ha='center', va='center', color='k',
                    bbox=dict(boxstyle='round,pad=0.1', fc='white', alpha=0.6, lw=0))
    for camera in sim.cameras:
        p, axis = camera.link_pose.t, camera.link_pose.R[:, 0]
        ax.plot(*p[:2], 'b^')
        ax.arrow(p[0], p[1], axis[0] * 0.3, axis[1] * 0.3, color='b', head_width=0.04)
        ax.annotate('%s (z %.2f)' % (camera.name, p[2]), p[:2], xytext=(4, -10), textcoords='offset points', color='b', fontsize=8)
    if frame.state.hand is not None:
        ax.plot(*frame.state.hand.t[:2], 'o', color=sim.person.skin.colour, ms=10, mec='k')
    name, start, end = frame.truth.action
    events = ', '.join(n for _, n in frame.truth.events)
    ax.set_title('t = %.1f s   action: %s   events: %s' % (frame.time, '%s [%.1f, %.1f]' % (name, start, end) if name else '-', events or '-'),
                 fontsize=8)
    ax.set_aspect('equal')
    ax.set_xlim(-1.6, 1.6)
    ax.set_ylim(-1.25, 0.85)
    ax.set_xlabel('world x (m)')
    ax.set_ylabel('world y (m)')
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def render_main(argv=None):
    parser = argparse.ArgumentParser(prog='render', description=__doc__)
    add_scene_arguments(parser)
    parser.add_argument('--time', type=float, default=None, help='scene time (s); default: the middle of the task')
    parser.add_argument('--out', required=True, help='output directory')
    args = parser.parse_args(argv)
    try:
        sim = simulator_from(args)
    except ConfigError as error:
        parser.exit(2, 'render: %s\n' % error)
    t = args.time if args.time is not None else sim.duration / 2
    frame = sim.frame(t)
    os.makedirs(args.out, exist_ok=True)
    for name, view in frame.views.items():
        cv2.imwrite(os.path.join(args.out, '%s_colour.png' % name), view.bgr)
        cv2.imwrite(os.path.join(args.out, '%s_depth.png' % name), depth_colour(view.depth))
    top_view(sim, frame, os.path.join(args.out, 'top.png'))
    print('render: t = %.2f s of %.1f s, %d camera(s) -> %s' % (t, sim.duration, len(frame.views), args.out))
    return 0


if __name__ == '__main__':
    sys.exit(render_main())
