"""Perception noise on test sequences (issue 9): missed events, spurious events, confused objects.

Applied to test sequences only (``a2sn evaluate --drop-events/--spurious-events/--confusion``),
each interval of a sequence in turn, in this order:
1. drop: the interval is removed with probability ``drop`` (the event was missed);
2. confusion: its object is replaced by one drawn from the object's row of the confusion
   matrix (the recogniser mistook it; the kind, present or moving, stays); a predicted
   label that maps to no known object removes the interval, as the node ignores it;
3. spurious: with probability ``spurious`` an event of another object (uniform among
   ``spurious_objects``, the objects the graphs know) is inserted over the same interval
   with the same kind, as when the recogniser sees one more object.
All draws come from the ``rng`` given, so a seed fixes the noisy sequences.
"""
import numpy as np

from .errors import A2SNError
from .sequences import Sequence, is_number, load_yaml, reject_unknown_keys

#: Predicted "object" of a confusion that the recogniser does not know: the event is lost.
LOST = 0
CONFUSION_KEYS = ("labels", "matrix", "objects")


def check_probability(name, p):
    if isinstance(p, bool) or not isinstance(p, (int, float)) or not 0.0 <= p <= 1.0:
        raise A2SNError("%s must be a probability in [0, 1], got %r" % (name, p))
    return float(p)


class EventNoise:
    """The noise of one evaluation; ``confusion`` from load_confusion (None: no confusion)."""

    def __init__(self, drop=0.0, spurious=0.0, confusion=None, spurious_objects=()):
        self.drop = check_probability("drop probability", drop)
        self.spurious = check_probability("spurious probability", spurious)
        self.confusion = confusion or {}
        self.spurious_objects = sorted(set(spurious_objects))
        if self.spurious > 0 and len(self.spurious_objects) < 2:
            raise A2SNError("spurious events need at least 2 known objects")

    @property
    def active(self):
        return self.drop > 0 or self.spurious > 0 or bool(self.confusion)

    def apply(self, sequence, rng):
        """A noisy copy of ``sequence``; the original is left as it is."""
        intervals = []
        for event, start, end in sequence.intervals:
            if self.drop and rng.random() < self.drop:
                continue
            obj, kind = divmod(event, 10)
            if obj in self.confusion:
                targets, probabilities = self.confusion[obj]
                obj = int(targets[rng.choice(len(targets), p=probabilities)])
                if obj == LOST:
                    continue
            intervals.append((obj * 10 + kind, start, end))
            if self.spurious and rng.random() < self.spurious:
                others = [o for o in self.spurious_objects if o != obj]
                intervals.append((int(others[rng.integers(len(others))]) * 10 + kind, start, end))
        return Sequence(sequence.name, sequence.action, intervals, sequence.attributes)

    def apply_all(self, sequences, rng):
        return [self.apply(s, rng) for s in sequences] if self.active else list(sequences)


def load_confusion(path, objects):
    """Confusion-matrix YAML -> {object id: (predicted object ids, probabilities)}.

    The file holds ``labels`` (perception labels), ``matrix`` (rows: true label, columns:
    predicted label, each row normalised here) and optionally ``objects`` (label -> object
    name; a label without entry names itself). When several labels are one object (two milk
    brands), the object's row is the mean of theirs: each is equally likely on the table.
    Labels of objects outside ``objects`` (KitchenObjects) never occur as true labels and,
    predicted, lose the event. Objects without a row are never confused. Read strictly: an
    unknown key, a label given twice, an ``objects`` entry for no label, or a matrix entry
    that is not a finite number is refused.
    """
    doc = load_yaml(path)
    if not isinstance(doc, dict) or not {"labels", "matrix"} <= set(doc):
        raise A2SNError("%s: a confusion matrix needs 'labels' and 'matrix'" % path)
    reject_unknown_keys(doc, CONFUSION_KEYS, path)
    labels, matrix, names = doc["labels"], doc["matrix"], doc.get("objects") or {}
    if not isinstance(labels, list) or not all(isinstance(x, str) and x for x in labels) \
            or not isinstance(names, dict):
        raise A2SNError("%s: 'labels' must be a list of names and 'objects' a mapping" % path)
    repeated = sorted({x for x in labels if labels.count(x) > 1})
    if repeated:
        raise A2SNError("%s: label %r is given twice" % (path, repeated[0]))
    for label, name in names.items():
        if label not in labels:
            raise A2SNError("%s: 'objects' maps %r, which is not one of the labels" % (path, label))
        if not isinstance(name, str) or not name:
            raise A2SNError("%s: 'objects' must map label %r to an object name" % (path, label))
    if not isinstance(matrix, list) or not all(isinstance(row, list) and all(is_number(p) for p in row)
                                               for row in matrix):
        raise A2SNError("%s: 'matrix' must be a square list of rows of numbers" % path)
    n = len(labels)
    m = np.array(matrix, dtype=float) if len(matrix) == n and all(len(row) == n for row in matrix) else None
    if m is None or (m < 0).any() or (m.sum(axis=1) <= 0).any():
        raise A2SNError("%s: 'matrix' must be %d x %d, >= 0, no empty row" % (path, n, n))
    m = m / m.sum(axis=1, keepdims=True)
    ids = [objects[names.get(x, x)].id if names.get(x, x) in objects else LOST for x in labels]
    rows = {}
    for i, obj in enumerate(ids):
        if obj != LOST:
            rows.setdefault(obj, []).append(m[i])
    if not rows:
        raise A2SNError("%s: none of its objects is in the object list (%s)" % (path, ", ".join(objects.names)))
    targets = sorted(set(ids))
    confusion = {}
    for obj, obj_rows in rows.items():
        mean = np.mean(obj_rows, axis=0)
        p = np.array([mean[[j for j, t in enumerate(ids) if t == target]].sum() for target in targets])
        confusion[obj] = (np.array(targets), p / p.sum())
    return confusion


class NoiseSettings:
    """The noise options of ``a2sn evaluate``, turned into an EventNoise once the object
    list and the training sequences (the objects spurious events are drawn from) are known."""

    def __init__(self, drop=0.0, spurious=0.0, confusion_path=None):
        self.drop = check_probability("--drop-events", drop)
        self.spurious = check_probability("--spurious-events", spurious)
        self.confusion_path = confusion_path

    def build(self, objects, train_sequences):
        confusion = load_confusion(self.confusion_path, objects) if self.confusion_path else None
        known = {e // 10 for s in train_sequences for e in s.onsets()}
        return EventNoise(self.drop, self.spurious, confusion, known)

    def describe(self):
        return {"drop_events": self.drop, "spurious_events": self.spurious, "confusion": self.confusion_path}
