"""Perception noise on test sequences: missed events, spurious events, confused objects.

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
from .confusion_matrix import LOST, load_confusion
from .errors import A2SNError
from .sequences import Sequence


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
