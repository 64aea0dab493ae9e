"""Graphs from master sequences and recordings together (``a2sn build --master-sequences M --sequences CSV...``).

The actions of the master-sequences file get generated training sequences (the training stream of
experiments.master_graphs, so they are the sequences a build from the file alone uses); the
actions of the CSVs (``a2sn demonstrations``) their recorded sequences. An action from both, or a
sequence name twice, is refused. The object list is the file's (its event ids stay) followed by
the recordings' other objects, sorted. With --train-params alpha, beta and gamma are chosen by
leave-one-out over all training sequences, generated ones included: recorded actions have no
generator to draw validation sequences from, and every action is validated the same way.

``recogniser_objects`` reads which objects a kitchen_recognition model can report, so that a CSV
naming an object the perception never reports is refused before graphs are built for it.
"""
import os

import numpy as np

from .errors import A2SNError
from .experiments import fit
from .objects import KitchenObjects
from .sequences import generate_sequences, load_labelled_sequences, load_master_sequences, read_labelled_csv
from .yaml_files import load_yaml

TRAINING_STREAM = 0  # experiments.master_graphs: the first of the seed's seven streams trains
RECOGNISER_FILE = "recogniser.yaml"  # kitchen_recognition's model description (OpenCV YAML)
NO_OBJECT_LABELS = ("background", "unknown")


def training_sequences(master_path, csv_paths, n_train, seed, hold_present=True):
    """(KitchenObjects, {action: [Sequence]}) of the master actions (generated) and the recorded ones."""
    master_objects, generators = load_master_sequences(master_path) if master_path else (KitchenObjects([]), {})
    recorded_names = sorted({row[0] for path in csv_paths for _, _, _, rows in read_labelled_csv(path) for row in rows})
    objects = KitchenObjects(master_objects.names + [n for n in recorded_names if n not in master_objects])
    _, lists = load_labelled_sequences(*csv_paths, objects=objects)
    train_by_action, seen = {}, {}
    for path, sequences in zip(csv_paths, lists):
        for seq in sequences:
            if seq.action in generators:
                raise A2SNError("action %s is given twice: in %s and in %s" % (seq.action, master_path, path))
            if seq.name in seen:
                raise A2SNError("sequence %s is given twice: in %s and in %s" % (seq.name, seen[seq.name], path))
            seen[seq.name] = path
            train_by_action.setdefault(seq.action, []).append(seq)
    if n_train < 1:
        raise A2SNError("--train must be >= 1")
    train_rng = np.random.default_rng(np.random.SeedSequence(seed).spawn(TRAINING_STREAM + 1)[TRAINING_STREAM])
    generated = generate_sequences(generators, n_train, train_rng, hold_present)
    return objects, dict(generated, **train_by_action)


def mixed_graphs(master_path, csv_paths, n_train, seed, settings, hold_present=True, progress=None):
    """(graphs, params, objects) from the master actions and the recorded ones (module docstring)."""
    objects, train_by_action = training_sequences(master_path, csv_paths, n_train, seed, hold_present)
    graphs, params = fit(train_by_action, objects, settings, None, progress)
    return graphs, params, objects


def recogniser_objects(model_dir, labels):
    """The object names a kitchen_recognition model reports: its labels mapped by ``labels``."""
    path = os.path.join(model_dir, RECOGNISER_FILE)
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise A2SNError("%s: cannot read the recogniser model: %s" % (path, e.strerror)) from None
    import yaml
    try:  # OpenCV writes a "%YAML:1.0" directive PyYAML does not take
        doc = yaml.safe_load(text.replace("%YAML:1.0", "", 1))
    except yaml.YAMLError as e:
        raise A2SNError("%s: invalid YAML: %s" % (path, str(e).splitlines()[0])) from None
    model_labels = doc.get("labels") if isinstance(doc, dict) else None
    if not isinstance(model_labels, list) or not all(isinstance(label, str) for label in model_labels):
        raise A2SNError("%s: expected a 'labels' list of names" % path)
    return sorted({labels.get(label, label) for label in model_labels} - set(NO_OBJECT_LABELS))


def check_known_objects(csv_paths, model_dir, labels_path):
    """A2SNError naming the first CSV object no label of the model maps to."""
    labels = load_yaml(labels_path) or {}
    if not isinstance(labels, dict):
        raise A2SNError("%s: expected a mapping from perception label to object name" % labels_path)
    known = recogniser_objects(model_dir, labels)
    for path in csv_paths:
        for name, _, _, rows in read_labelled_csv(path):
            for obj, _, _, _ in rows:
                if obj not in known:
                    raise A2SNError("%s: sequence %s names object %r, which the recogniser model %s never reports "
                                    "(it knows: %s)" % (path, name, obj, model_dir, ", ".join(known)))
