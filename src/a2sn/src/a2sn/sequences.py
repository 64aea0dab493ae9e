"""Event sequences: generated from master sequences (thesis §13.1.3) or read from labelled CSV.

A sequence is a list of event intervals ``[start_s, end_s)``; an event is *active* while
its interval lasts. Graph building uses the order of the onsets, running uses the intervals.
"""
import csv
import math
from collections import Counter, namedtuple

from .errors import A2SNError
from .objects import PRESENT, KitchenObjects, kind_name, parse_kind
from .yaml_files import is_number, load_yaml, reject_unknown_keys

EventInterval = namedtuple("EventInterval", "event start end")
EventSpec = namedtuple("EventSpec", "event min_s max_s")

CSV_COLUMNS = ("sequence", "action", "object", "event", "start_s", "end_s")


class Sequence:
    """One labelled recording or generated instance of an action.

    ``attributes`` holds the extra CSV columns (e.g. ``subject``), constant per sequence.
    """

    def __init__(self, name, action, intervals, attributes=None):
        self.name = name
        self.action = action
        self.intervals = sorted((EventInterval(int(e), float(s), float(t)) for e, s, t in intervals),
                                key=lambda iv: (iv.start, iv.end, iv.event))
        self.attributes = dict(attributes or {})

    @property
    def duration(self):
        """Action runtime T: the sequence starts at 0 and lasts until its last event ends."""
        return max((iv.end for iv in self.intervals), default=0.0)

    def onsets(self):
        """Event ids in the order they started: the state transitions used to build a graph."""
        return [iv.event for iv in self.intervals]

    def n_ticks(self, dt):
        return max(1, int(math.ceil(self.duration / dt - 1e-9)))

    def active_per_tick(self, dt):
        """Events active during each tick ``[k dt, (k+1) dt)``: overlapping the tick counts,
        so an event shorter than a tick is still seen once (as a node collecting the events
        observed since its last update would)."""
        ticks = [set() for _ in range(self.n_ticks(dt))]
        for iv in self.intervals:
            first = int(math.floor(iv.start / dt))
            last = max(first, int(math.ceil(iv.end / dt)) - 1)
            for k in range(first, min(last, len(ticks) - 1) + 1):
                ticks[k].add(iv.event)
        return [sorted(t) for t in ticks]

    def __repr__(self):
        return "Sequence(%r, %r, %d events)" % (self.name, self.action, len(self.intervals))


class SequenceGenerator:
    """Master sequence: ordered steps of unordered events, each with a min/max duration.

    ``generate`` draws one instance: every step's events in a random order, one event after
    the other, each lasting a uniform random duration in [min_s, max_s]. A "present" event
    then stays active until the sequence ends (``hold_present``, the default): an object
    brought to the table stays there, which is what the perception reports. Without it
    every event is active only for its own duration.
    """

    def __init__(self, steps=(), action=""):
        self.action = action
        self.step_list = []
        for step in steps:
            self.add_step(step)

    def add_step(self, step):
        step = [EventSpec(int(e), float(lo), float(hi)) for e, lo, hi in step]
        if not step:
            raise A2SNError("a step must hold at least one event")
        for spec in step:
            if not 0 < spec.min_s <= spec.max_s:
                raise A2SNError("event %d: need 0 < min_s <= max_s, got %g, %g"
                                % (spec.event, spec.min_s, spec.max_s))
        self.step_list.append(step)

    def empty(self):
        self.step_list = []

    def copy(self):
        return SequenceGenerator(self.step_list, self.action)

    def variations(self):
        """Number of distinct event orders: per step n! / (repeats!), multiplied over steps."""
        total = 1
        for step in self.step_list:
            count = math.factorial(len(step))
            for repeats in Counter(spec.event for spec in step).values():
                count //= math.factorial(repeats)
            total *= count
        return total

    def generate(self, rng, name=None, hold_present=True):
        """One instance, drawn from ``rng`` (a numpy Generator) only, so a seed fixes it."""
        t = 0.0
        intervals = []
        for step in self.step_list:
            for i in rng.permutation(len(step)):
                spec = step[i]
                duration = rng.uniform(spec.min_s, spec.max_s)
                intervals.append([spec.event, t, t + duration])
                t += duration
        if hold_present:
            for interval in intervals:
                if interval[0] % 10 == PRESENT:
                    interval[2] = t
        return Sequence(name or self.action, self.action, intervals)


MASTER_KEYS = ("objects", "actions")
ACTION_KEYS = ("steps",)
EVENT_KEYS = ("object", "event", "min_s", "max_s")


def load_master_sequences(path):
    """Master-sequences YAML (DESIGN.md) -> (KitchenObjects, {action: SequenceGenerator})."""
    doc = load_yaml(path)
    if not isinstance(doc, dict) or "objects" not in doc or "actions" not in doc:
        raise A2SNError("%s: expected a mapping with 'objects' and 'actions'" % path)
    reject_unknown_keys(doc, MASTER_KEYS, path)
    if not isinstance(doc["objects"], list):
        raise A2SNError("%s: 'objects' must be a list of names" % path)
    try:
        objects = KitchenObjects(doc["objects"])
    except A2SNError as e:
        raise A2SNError("%s: %s" % (path, e)) from None
    actions = doc["actions"]
    if not isinstance(actions, dict) or not actions:
        raise A2SNError("%s: 'actions' must be a non-empty mapping" % path)
    generators = {}
    for action, spec in actions.items():
        if not isinstance(action, str) or not action.strip():
            raise A2SNError("%s: action names must be non-empty strings, got %r" % (path, action))
        where = "%s: action %s" % (path, action)
        steps = spec.get("steps") if isinstance(spec, dict) else None
        if not isinstance(steps, list) or not steps:
            raise A2SNError("%s: needs a non-empty 'steps' list" % where)
        reject_unknown_keys(spec, ACTION_KEYS, where)
        generator = SequenceGenerator(action=action)
        for i, step in enumerate(steps, 1):
            step_where = "%s step %d" % (where, i)
            if not isinstance(step, list):
                raise A2SNError("%s: must be a list of events" % step_where)
            parsed = []
            for item in step:
                if not isinstance(item, dict) or not set(EVENT_KEYS) <= set(item):
                    raise A2SNError("%s: each event needs object, event, min_s, max_s" % step_where)
                reject_unknown_keys(item, EVENT_KEYS, step_where)
                if not isinstance(item["object"], str) or not is_number(item["min_s"]) or not is_number(item["max_s"]):
                    raise A2SNError("%s: object must be a name, min_s and max_s numbers" % step_where)
                try:
                    parsed.append((objects.event_id(item["object"], item["event"]), item["min_s"], item["max_s"]))
                except A2SNError as e:
                    raise A2SNError("%s: %s" % (step_where, e)) from None
            try:
                generator.add_step(parsed)
            except A2SNError as e:
                raise A2SNError("%s: %s" % (step_where, e)) from None
        generators[action] = generator
    return objects, generators


def generate_sequences(generators, n_per_action, rng, hold_present=True):
    """``n_per_action`` instances of every action, action by action, from one rng."""
    return {action: [gen.generate(rng, "%s_%d" % (action, i), hold_present) for i in range(n_per_action)]
            for action, gen in generators.items()}


def group_by_action(sequences):
    """{action: [its sequences]}, in the order given."""
    out = {}
    for seq in sequences:
        out.setdefault(seq.action, []).append(seq)
    return out


def generate_tests(generators, n_tests, rng, hold_present=True):
    """The thesis's test phase (§15.2): ``n_tests`` times, a random action, one instance of it."""
    actions = list(generators)
    picks = rng.integers(len(actions), size=n_tests)
    return [generators[actions[a]].generate(rng, "test_%d" % i, hold_present) for i, a in enumerate(picks)]


def read_labelled_csv(path):
    """Labelled-sequences CSV -> list of (name, action, attributes, [(object, kind, start, end)]).

    Object names are kept as text: the caller fixes the object list (see load_labelled_sequences).
    """
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            header = reader.fieldnames or []
            missing = [c for c in CSV_COLUMNS if c not in header]
            if missing:
                raise A2SNError("%s: missing column(s): %s" % (path, ", ".join(missing)))
            extra = [c for c in header if c not in CSV_COLUMNS]
            raw = {}
            for line, row in enumerate(reader, 2):
                if None in row or any(row[c] is None for c in header):
                    raise A2SNError("%s line %d: expected %d fields" % (path, line, len(header)))
                try:
                    start, end = float(row["start_s"]), float(row["end_s"])
                    kind = parse_kind(row["event"])
                except (ValueError, A2SNError) as e:
                    raise A2SNError("%s line %d: %s" % (path, line, e)) from None
                if not (math.isfinite(start) and math.isfinite(end)) or start < 0 or end < start:
                    raise A2SNError("%s line %d: need 0 <= start_s <= end_s" % (path, line))
                name, obj = row["sequence"].strip(), row["object"].strip()
                if not name or not obj or not row["action"].strip():
                    raise A2SNError("%s line %d: empty sequence, action or object" % (path, line))
                attrs = {c: row[c] for c in extra}
                entry = raw.setdefault(name, (row["action"].strip(), attrs, []))
                if entry[0] != row["action"].strip() or entry[1] != attrs:
                    raise A2SNError("%s line %d: sequence %s changes its action or %s"
                                    % (path, line, name, "/".join(extra) or "columns"))
                entry[2].append((obj, kind, start, end))
    except OSError as e:
        raise A2SNError("%s: cannot read: %s" % (path, e.strerror)) from None
    except csv.Error as e:
        raise A2SNError("%s: invalid CSV: %s" % (path, e)) from None
    except UnicodeDecodeError as e:
        raise A2SNError("%s: not UTF-8 text (byte %d)" % (path, e.start)) from None
    if not raw:
        raise A2SNError("%s: no sequences" % path)
    return [(name, action, attrs, rows) for name, (action, attrs, rows) in raw.items()]


def load_labelled_sequences(*paths, objects=None):
    """One list of Sequences per CSV path, with one shared object list.

    Without ``objects`` the list is the sorted union of the object names of all files, so
    training and test files agree on event ids; with it, an unknown object is an error.
    """
    raws = [read_labelled_csv(p) for p in paths]
    if objects is None:
        names = sorted({row[0] for raw in raws for _, _, _, rows in raw for row in rows})
        objects = KitchenObjects(names)
    result = []
    for path, raw in zip(paths, raws):
        seqs = []
        for name, action, attrs, rows in raw:
            try:
                intervals = [(objects.event_id(o, k), s, e) for o, k, s, e in rows]
            except A2SNError as e:
                raise A2SNError("%s: sequence %s: %s" % (path, name, e)) from None
            seqs.append(Sequence(name, action, intervals, attrs))
        result.append(seqs)
    return objects, result


def write_labelled_csv(path, sequences, objects, extra_columns=()):
    """Write Sequences as labelled-sequences CSV (rows ordered by sequence, then onset)."""
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(CSV_COLUMNS + tuple(extra_columns))
        for seq in sequences:
            for iv in seq.intervals:
                writer.writerow([seq.name, seq.action, objects.object_name(iv.event), kind_name(iv.event % 10),
                                 "%.3f" % iv.start, "%.3f" % iv.end]
                                + [seq.attributes.get(c, "") for c in extra_columns])

