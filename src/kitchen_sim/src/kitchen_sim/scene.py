"""The kitchen from YAML: room, table with sink and hob, shelves, objects, person.

World frame (REP 103): x along the table, y towards the back wall, z up, origin
on the floor below the table centre. An object's pose is the centre of its
ground-truth box (the box includes a mug's handle), z up when standing.
"""
import numpy as np

from .config import ConfigError, Section, load_yaml
from .geometry import Pose, rot_z
from .render import INNER, SIDE, TOP, Primitive, Shape

# Id-buffer labels: objects use 1..N (their index + 1), the scenery these.
FLOOR, WALL, TABLE, SHELF, PERSON = 200, 201, 202, 203, 210

SHAPES = ('box', 'hexagonal_prism', 'cylinder')


def luminance(rgb):
    return rgb @ np.array([0.299, 0.587, 0.114], dtype=np.float32)


class Material:
    """Colour of a surface: main colour, horizontal label bands, lid and inside colours.

    Band heights are fractions of the primitive's height, so a label band makes
    colour histograms realistic (a main colour plus a second one). The infrared
    albedo defaults to the visible luminance.
    """

    def __init__(self, colour, top=None, inner=None, bands=(), ir_albedo=None):
        self.colour = np.asarray(colour, np.float32)
        self.top = self.colour if top is None else np.asarray(top, np.float32)
        self.inner = self.colour * 0.7 if inner is None else np.asarray(inner, np.float32)
        self.bands = [(lo, hi, np.asarray(c, np.float32)) for lo, hi, c in bands]
        self.ir_albedo = ir_albedo

    def shade(self, points, face, shape):
        """Albedo rgb (N, 3) and infrared albedo (N,) at local hit points (3, N)."""
        rgb = np.empty((len(face), 3), np.float32)
        rgb[:] = self.colour
        if self.bands:
            height = (points[2] + shape.top) / (2 * shape.top)
            side = face == SIDE
            for lo, hi, colour in self.bands:
                rgb[side & (height >= lo) & (height < hi)] = colour
        rgb[face == TOP] = self.top
        rgb[face == INNER] = self.inner
        return rgb, self._ir(rgb)

    def _ir(self, rgb):
        return luminance(rgb) if self.ir_albedo is None else np.full(len(rgb), self.ir_albedo, np.float32)


class TableMaterial(Material):
    """Worktop with a dark glass-ceramic hob (cooking-zone rings) and a steel sink (the cavity)."""

    def __init__(self, colour, hob, sink_colour):
        super().__init__(colour, inner=sink_colour)
        self.hob = hob

    def shade(self, points, face, shape):
        rgb, ir = super().shade(points, face, shape)
        hob = self.hob
        dx, dy = points[0] - hob['centre'][0], points[1] - hob['centre'][1]
        on_hob = (face == TOP) & (np.abs(dx) <= hob['size'][0] / 2) & (np.abs(dy) <= hob['size'][1] / 2)
        rgb[on_hob] = hob['colour']
        ring = np.zeros(len(face), bool)
        for zx, zy, radius in hob['zones']:
            ring |= np.abs(np.hypot(dx - zx, dy - zy) - radius) < 0.006
        rgb[on_hob & ring] = hob['zone_colour']
        ir[on_hob] = hob['ir_albedo']
        return rgb, ir


class TileMaterial(Material):
    """Floor tiles: two alternating colours on a square grid (world x, y)."""

    def __init__(self, colour, second, tile):
        super().__init__(colour)
        self.second, self.tile = np.asarray(second, np.float32), tile

    def shade(self, points, face, shape):
        rgb, _ = super().shade(points, face, shape)
        odd = (np.floor(points[0] / self.tile) + np.floor(points[1] / self.tile)) % 2 == 1
        rgb[odd] = self.second
        return rgb, self._ir(rgb)


class ObjectModel:
    """One kitchen object: shape, ground-truth box size, primitives in its own frame."""

    def __init__(self, name, index, shape, category, size, parts, shelf):
        self.name, self.index, self.shape, self.category = name, index, shape, category
        self.size = np.asarray(size, float)     # box edge lengths x, y, z
        self.parts = parts                      # Primitives with poses relative to the object
        self.shelf = shelf

    @property
    def label(self):
        return self.index + 1

    @property
    def footprint_radius(self):
        return float(np.hypot(self.size[0], self.size[1]) / 2)

    def primitives(self, pose):
        return [part.placed(pose) for part in self.parts]


class Shelf:
    """A shelf unit beside the table; objects start and end on its top board."""

    def __init__(self, name, centre, size, boards, thickness, colour):
        self.name, self.centre, self.size = name, np.asarray(centre, float), np.asarray(size, float)
        self.boards, self.thickness, self.colour = sorted(boards), thickness, colour

    @property
    def surface_z(self):
        return self.boards[-1]

    def primitives(self):
        mat = Material(self.colour)
        cx, cy = self.centre
        sx, sy = self.size
        prims = [Primitive(Shape.box([sx, sy, self.thickness]), Pose(t=[cx, cy, z - self.thickness / 2]), mat, SHELF)
                 for z in self.boards]
        for side in (-1, 1):    # side panels at both y ends, from the floor to the top board
            prims.append(Primitive(Shape.box([sx, 0.02, self.surface_z]),
                                   Pose(t=[cx, cy + side * (sy / 2 - 0.01), self.surface_z / 2]), mat, SHELF))
        outer = np.sign(cx) or 1.0   # back panel on the side away from the table
        prims.append(Primitive(Shape.box([0.02, sy, self.surface_z]),
                               Pose(t=[cx + outer * (sx / 2 - 0.01), cy, self.surface_z / 2]), mat, SHELF))
        return prims


class Kitchen:
    """Everything static plus the object models, read from a kitchen YAML file."""

    def __init__(self, path):
        config = load_yaml(path)
        self.path = path
        self._read_table(config.section('table'))
        self._read_room(config.section('room', required=False))
        self.shelves = {}
        for name, entry in config.items('shelves'):
            self.shelves[name] = Shelf(name, entry.vector('centre', 2), entry.vector('size', 2),
                                       [float(z) for z in entry.list('boards')],
                                       entry.number('thickness', 0.025, 0.005), entry.colour('colour', '#8a6a48'))
        self.objects = [self._read_object(i, name, entry) for i, (name, entry) in enumerate(config.items('objects'))]
        self.by_name = {obj.name: obj for obj in self.objects}
        self.task_objects = self._read_task_objects(config)
        placement = config.section('placement')
        self.task_region = self._region(placement, 'task_region')
        self.static_region = self._region(placement, 'static_region')
        self.gap = placement.number('gap', 0.02, 0.0)
        self.person = config.section('person')
        self.timing = config.section('timing', required=False)
        self.shelf_poses = self._shelf_slots()
        self.scenery = self._scenery()

    # -- reading ---------------------------------------------------------------

    def _read_table(self, table):
        self.table_size = table.vector('size', 2)
        self.table_height = table.number('height', 0.9, 0.2, 2.0)
        self.table_thickness = table.number('thickness', 0.04, 0.01)
        self.table_colour = table.colour('colour')
        sink, hob = table.section('sink'), table.section('hob')
        self.sink = {'centre': sink.vector('centre', 2), 'size': sink.vector('size', 2),
                     'depth': sink.number('depth', 0.18, 0.02), 'colour': sink.colour('colour', '#a9adb1')}
        self.hob = {'centre': hob.vector('centre', 2), 'size': hob.vector('size', 2),
                    'colour': hob.colour('colour', '#151517'), 'zone_colour': hob.colour('zone_colour', '#3a3a3e'),
                    'ir_albedo': hob.number('ir_albedo', 0.03, 0.0, 1.0),
                    'zones': [tuple(Section({'zone': z}, hob.where).vector('zone', 3))
                              for z in hob.list('zones', [])]}
        for name, region in (('sink', self.sink), ('hob', self.hob)):
            if np.any(np.abs(region['centre']) + region['size'] / 2 > self.table_size / 2):
                raise table.error(name, 'does not lie inside the table top')

    def _read_room(self, room):
        self.floor = (room.colour('floor_colour', '#b9b1a3'), room.colour('floor_second_colour', '#a79f92'),
                      room.number('floor_tile', 0.3, 0.01))
        self.wall_y = room.number('wall_y', 0.75)
        self.wall_colour = room.colour('wall_colour', '#e6e2d8')

    def _read_object(self, index, name, entry, on_shelf=True):
        shape = entry.string('shape', choices=SHAPES)
        category = entry.string('category', 'cylinder' if shape == 'cylinder' else 'box', choices=('box', 'cylinder'))
        bands = []
        for i, band in enumerate(entry.list('bands', [])):
            b = Section(band, '%s.bands[%d]' % (entry.where, i))
            lo, hi = b.number('from', low=0.0, high=1.0), b.number('to', low=0.0, high=1.0)
            if hi <= lo:
                raise b.error('to', 'must be above from')
            bands.append((lo, hi, b.colour('colour')))
        colour = entry.colour('colour')
        ir = entry.number('ir_albedo', low=0.0, high=1.0) if 'ir_albedo' in entry else None
        material = Material(colour, entry.colour('top') if 'top' in entry else None,
                            entry.colour('inner') if 'inner' in entry else None, bands, ir)
        label = index + 1
        if shape == 'box':
            size = entry.vector('size', 3)
            parts = [Primitive(Shape.box(size), Pose(), material, label)]
        elif shape == 'hexagonal_prism':
            across, height = entry.vector('size', 2)
            body = Shape.hexagonal_prism(across, height)
            size = body.half_extents * 2
            parts = [Primitive(body, Pose(), material, label)]
        else:
            diameter, height = entry.vector('size', 2)
            size, parts = self._cylinder_parts(entry, diameter, height, material, label)
        if np.any(size <= 0):
            raise entry.error('size', 'sizes must be positive')
        if not on_shelf:
            return ObjectModel(name, index, shape, category, size, parts, None)
        shelf = entry.string('shelf')
        if shelf not in self.shelves:
            raise entry.error('shelf', 'unknown shelf %r (known: %s)' % (shelf, ', '.join(self.shelves)))
        return ObjectModel(name, index, shape, category, size, parts, shelf)

    @staticmethod
    def _cylinder_parts(entry, diameter, height, material, label):
        """A can or jar, or a mug: hollow with a handle (three bars around a hole)."""
        radius = diameter / 2
        handle = entry.section('handle', required=False)
        extent = handle.number('extent', 0.03, 0.005) if 'handle' in entry else 0.0
        body_x = -extent / 2
        cavity, cavity_z = None, 0.0
        if 'hollow' in entry:
            hollow = entry.section('hollow')
            wall, bottom = hollow.number('wall', 0.006, 0.001), hollow.number('bottom', 0.01, 0.001)
            depth = height - bottom + 0.01          # the cavity pokes 1 cm out of the top (see Primitive)
            cavity = Shape.cylinder(radius - wall, depth)
            cavity_z = height / 2 + 0.01 - depth / 2
        parts = [Primitive(Shape.cylinder(radius, height), Pose(t=[body_x, 0.0, 0.0]), material, label, cavity, [0.0, 0.0, cavity_z])]
        if extent:
            bar = handle.number('thickness', 0.01, 0.002)
            width = handle.number('width', 0.014, 0.002)
            span = handle.number('height', 0.6 * height, 0.01)
            outer_x = radius + extent / 2
            inner_x = body_x + radius - 0.004       # bars start inside the wall so no gap shows
            z_mid = 0.05 * height
            plain = Material(material.colour, ir_albedo=material.ir_albedo)
            parts.append(Primitive(Shape.box([bar, width, span]), Pose(t=[outer_x - bar / 2, 0.0, z_mid]), plain, label))
            for sign in (-1, 1):
                parts.append(Primitive(Shape.box([outer_x - inner_x, width, bar]),
                                       Pose(t=[(outer_x + inner_x) / 2, 0.0, z_mid + sign * (span - bar) / 2]), plain, label))
        return np.array([diameter + extent, diameter, height]), parts

    def _read_task_objects(self, config):
        """A2SN object name -> kitchen object name (identity for names the kitchen already has)."""
        mapping = {}
        section = config.section('task_objects', required=False)
        for key in section.keys():
            target = section.string(key)
            if target not in {obj.name for obj in self.objects}:
                raise section.error(key, 'names no object of the kitchen: %r' % target)
            mapping[key] = target
        return mapping

    def _region(self, placement, key):
        x0, x1, y0, y1 = placement.vector(key, 4)
        half = self.table_size / 2
        if not (-half[0] <= x0 < x1 <= half[0] and -half[1] <= y0 < y1 <= half[1]):
            raise placement.error(key, '[x0, x1, y0, y1] must be an area of the table top')
        return np.array([x0, x1, y0, y1])

    def add_table_objects(self, path, names):
        """Appends the named objects of an objects file (kitchen.yaml's format, no shelf) that the
        kitchen does not have yet, with the next labels: objects only a staged scene puts on the
        table, so they have no home pose (shelf_poses None)."""
        entries = dict(load_yaml(path).items('objects'))
        for name in names:
            if name in self.by_name:
                continue
            if name not in entries:
                raise ConfigError('%s: no object %r (known: %s)' % (path, name, ', '.join(sorted(entries))))
            obj = self._read_object(len(self.objects), name, entries[name], on_shelf=False)
            self.objects.append(obj)
            self.by_name[name] = obj
            self.shelf_poses[name] = None

    # -- derived ---------------------------------------------------------------

    def kitchen_object(self, task_name):
        """The kitchen object playing an A2SN object (e.g. 'milk' -> lletnostra)."""
        name = self.task_objects.get(task_name, task_name)
        if name not in self.by_name:
            raise ConfigError('%s: A2SN object %r is not a kitchen object; map it under task_objects'
                              % (self.path, task_name))
        return self.by_name[name]

    def resting_pose(self, obj, x, y, yaw, surface_z):
        return Pose(rot_z(yaw), [x, y, surface_z + obj.size[2] / 2])

    def _shelf_slots(self):
        """Home pose of every object: in a row along its shelf's top board, handles towards the table."""
        poses = {}
        for shelf in self.shelves.values():
            members = [obj for obj in self.objects if obj.shelf == shelf.name]
            widths = [obj.size[1] for obj in members]
            total = sum(widths) + self.gap * 2 * max(len(members) - 1, 0)
            if total > shelf.size[1] - 0.04:
                raise ConfigError('%s: the objects of shelf %r need %.2f m, it is %.2f m long'
                                  % (self.path, shelf.name, total, shelf.size[1]))
            y = shelf.centre[1] - total / 2
            towards_table = np.pi if shelf.centre[0] > 0 else 0.0
            for obj, width in zip(members, widths):
                x = shelf.centre[0] - np.sign(shelf.centre[0]) * 0.03    # a little towards the table edge
                poses[obj.name] = self.resting_pose(obj, x, y + width / 2, towards_table, shelf.surface_z)
                y += width + 2 * self.gap
        return poses

    def _scenery(self):
        h, th = self.table_height, self.table_thickness
        sx, sy = self.table_size
        sink = self.sink
        basin = Shape.box([sink['size'][0], sink['size'][1], sink['depth'] + 0.01])
        top_pose = Pose(t=[0.0, 0.0, h - th / 2])
        basin_z = th / 2 + 0.01 - (sink['depth'] + 0.01) / 2     # basin top 1 cm above the worktop
        table_mat = TableMaterial(self.table_colour, self.hob, sink['colour'])
        prims = [Primitive(Shape.box([sx, sy, th]), top_pose, table_mat, TABLE,
                           basin, [sink['centre'][0], sink['centre'][1], basin_z])]
        leg = Material(self.table_colour * 0.8)
        for lx in (-1, 1):
            for ly in (-1, 1):
                prims.append(Primitive(Shape.box([0.05, 0.05, h - th]),
                                       Pose(t=[lx * (sx / 2 - 0.05), ly * (sy / 2 - 0.05), (h - th) / 2]), leg, TABLE))
        floor_a, floor_b, tile = self.floor
        prims.append(Primitive(Shape.rectangle(8.0, 8.0), Pose(), TileMaterial(floor_a, floor_b, tile), FLOOR))
        facing_room = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])   # local z = world -y
        prims.append(Primitive(Shape.rectangle(8.0, 3.0), Pose(facing_room, [0.0, self.wall_y, 1.5]), Material(self.wall_colour), WALL))
        for shelf in self.shelves.values():
            prims.extend(shelf.primitives())
        return prims
