"""The object recogniser's confusion matrix (thesis Fig 14.1), read strictly.

Read by the test noise (event_noise: confused objects) and by the nearest matching
(engine.NearestMatching.confusion: an observed object also counts for the ones the
perception takes it for).
"""
import numpy as np

from .errors import A2SNError
from .yaml_files import is_number, load_yaml, reject_unknown_keys

#: Predicted "object" of a confusion that the recogniser does not know: the event is lost.
LOST = 0
CONFUSION_KEYS = ("labels", "matrix", "objects")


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
