"""Graph directories of the evidence recogniser (``a2sn build``, the node): write and load strictly.

One ``<action>.yaml`` per action and a ``decision.yaml``:

    format: a2sn-evidence-graph/1             recogniser: evidence
    action: coffee                            smoothing: 1.0
    objects: [cereals, cacao, ...]            order_weight: 0.25
    sequences: 5                              duration_weight: 0.0
    onsets:                                   burstiness: 0.1
                                              pooled_kinds: true
                                              threshold: 3      # log-odds
      - {event: 91, count: 5, active_s: 210}  rate_hz: 1.0
    transitions:                              max_false_positives: 0.05
      - {source: 0, target: 91, count: 5}     n_validation: 300
                                              n_folds: 1

``burstiness`` and ``pooled_kinds`` may be absent (older directories: 0, no repeat discount; false,
each action's own share of present and moving onsets). ``source: 0`` is the
start node, ``active_s`` the seconds the event was active in the action's training sequences.
The counts must agree: the transitions into an event add up to its onsets (each onset follows
one node) and those out of the start node to the sequences. A key the format does not have, a
missing key or a value of the wrong type is refused with the file and the key named.
"""
import glob
import os

import yaml

from .confidence import MAX_FALSE_POSITIVES
from .decision import PARAMETERS_FILE
from .engine import check_rate
from .errors import A2SNError
from .evidence import START, EvidenceGraph, EvidenceModel
from .yaml_files import is_number, load_yaml, reject_unknown_keys

FORMAT = "a2sn-evidence-graph/1"
RECOGNISER = "evidence"
GRAPH_KEYS = ("format", "action", "objects", "sequences", "onsets", "transitions")
DECISION_KEYS = ("recogniser", "smoothing", "order_weight", "duration_weight", "threshold", "rate_hz",
                 "max_false_positives", "n_validation", "n_folds")
#: key: its value in the directories written before it
OPTIONAL_DECISION_KEYS = {"burstiness": 0.0, "pooled_kinds": False}
INF = float("inf")


def save_model(out_dir, model, rate_hz, selection):
    """The model's graphs and decision.yaml in ``out_dir`` (created if needed)."""
    os.makedirs(out_dir, exist_ok=True)
    for g in model.graphs:
        doc = {"format": FORMAT, "action": g.action, "objects": list(model.objects or []), "sequences": g.n_sequences,
               "onsets": [{"event": int(e), "count": int(c), "active_s": float(g.active_s[e])}
                          for e, c in sorted(g.onsets.items())],
               "transitions": [{"source": int(s), "target": int(t), "count": int(c)}
                               for (s, t), c in sorted(g.transitions.items())]}
        with open(os.path.join(out_dir, "%s.yaml" % g.action), "w") as f:
            yaml.safe_dump(doc, f, default_flow_style=None, sort_keys=False)
    decision = {"recogniser": RECOGNISER, "smoothing": model.smoothing, "order_weight": model.order_weight,
                "duration_weight": model.duration_weight, "burstiness": model.burstiness,
                "pooled_kinds": model.pooled_kinds,
                "threshold": float(model.threshold), "rate_hz": float(rate_hz),
                "max_false_positives": MAX_FALSE_POSITIVES, "n_validation": int(selection["n_validation"]),
                "n_folds": int(selection["n_folds"])}
    with open(os.path.join(out_dir, PARAMETERS_FILE), "w") as f:
        yaml.safe_dump(decision, f, sort_keys=False)


def is_evidence_dir(path):
    """True when ``path``'s decision.yaml names the evidence recogniser."""
    decision = os.path.join(path, PARAMETERS_FILE)
    if not os.path.exists(decision):
        return False
    doc = load_yaml(decision)
    return isinstance(doc, dict) and doc.get("recogniser") == RECOGNISER


def _count(value, where):
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise A2SNError("%s must be an integer >= 0, got %r" % (where, value))
    return value


def _seconds(value, where):
    if not is_number(value) or value < 0:
        raise A2SNError("%s must be a number >= 0, got %r" % (where, value))
    return float(value)


def _mapping_with(doc, keys, where, optional=()):
    """``doc`` is a mapping with exactly ``keys`` (and maybe ``optional``), else A2SNError naming
    ``where`` and the key."""
    if not isinstance(doc, dict):
        raise A2SNError("%s must be a mapping" % where)
    reject_unknown_keys(doc, tuple(keys) + tuple(optional), where)
    missing = [k for k in keys if k not in doc]
    if missing:
        raise A2SNError("%s: missing key %r" % (where, missing[0]))
    return doc


def _entries(doc, key, fields, numbers=()):
    entries = doc.get(key)
    if not isinstance(entries, list):
        raise A2SNError("%s must be a list" % key)
    out = []
    for i, entry in enumerate(entries):
        where = "%s[%d]" % (key, i)
        _mapping_with(entry, fields, where)
        out.append(tuple((_seconds if f in numbers else _count)(entry[f], "%s: %s" % (where, f)) for f in fields))
    return out


def graph_from_dict(doc):
    """Validate and rebuild one exported EvidenceGraph (and its object list)."""
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise A2SNError("not an evidence graph (expected format: %s)" % FORMAT)
    _mapping_with(doc, GRAPH_KEYS, "graph")
    if not isinstance(doc["action"], str) or not doc["action"]:
        raise A2SNError("action must be a non-empty string")
    if not isinstance(doc["objects"], list) or not all(isinstance(o, str) for o in doc["objects"]):
        raise A2SNError("objects must be a list of names")
    n_sequences = _count(doc["sequences"], "sequences")
    onset_entries = _entries(doc, "onsets", ("event", "count", "active_s"), numbers=("active_s",))
    onsets = {e: c for e, c, _ in onset_entries}
    active_s = {e: seconds for e, _, seconds in onset_entries}
    transitions = {(s, t): c for s, t, c in _entries(doc, "transitions", ("source", "target", "count"))}
    for (source, target) in transitions:
        if target not in onsets or (source != START and source not in onsets):
            raise A2SNError("transition %d -> %d joins an event without onsets" % (source, target))
    for event, count in onsets.items():
        if event == START or sum(c for (_, t), c in transitions.items() if t == event) != count:
            raise A2SNError("the transitions into event %d do not add up to its %d onsets" % (event, count))
    if sum(c for (s, _), c in transitions.items() if s == START) != n_sequences:
        raise A2SNError("the transitions out of the start node do not add up to its %d sequences" % n_sequences)
    return EvidenceGraph(doc["action"], onsets, transitions, n_sequences, active_s), doc["objects"]


def _load_decision(path):
    doc = dict(OPTIONAL_DECISION_KEYS, **_mapping_with(load_yaml(path), DECISION_KEYS, path, OPTIONAL_DECISION_KEYS))
    for key, low, high in (("smoothing", 0.0, INF), ("order_weight", 0.0, 1.0), ("duration_weight", 0.0, INF),
                           ("burstiness", 0.0, INF), ("threshold", 0.0, INF), ("max_false_positives", 0.0, 1.0)):
        value = doc[key]
        if not is_number(value) or not low <= value <= high or (key == "smoothing" and value == 0):
            raise A2SNError("%s: %s must be a number in %s, got %r"
                            % (path, key, "(0, inf)" if key == "smoothing" else "[%g, %g]" % (low, high), value))
    if not isinstance(doc["pooled_kinds"], bool):
        raise A2SNError("%s: pooled_kinds must be true or false, got %r" % (path, doc["pooled_kinds"]))
    try:
        check_rate(doc["rate_hz"])
        for key in ("n_validation", "n_folds"):
            _count(doc[key], key)
    except A2SNError as e:
        raise A2SNError("%s: %s" % (path, e)) from None
    return doc


def load_model_dir(path):
    """(EvidenceModel, {rate_hz}) from a directory written by save_model."""
    if not os.path.isdir(path):
        raise A2SNError("%s: not a directory" % path)
    decision = _load_decision(os.path.join(path, PARAMETERS_FILE))
    graphs, object_lists = [], set()
    for f in sorted(glob.glob(os.path.join(path, "*.yaml"))):
        if os.path.basename(f) == PARAMETERS_FILE:
            continue
        try:
            graph, objects = graph_from_dict(load_yaml(f))
        except A2SNError as e:
            raise A2SNError("%s: %s" % (f, e)) from None
        graphs.append(graph)
        object_lists.add(tuple(objects))
    if not graphs:
        raise A2SNError("%s: no graph YAML files" % path)
    if len(object_lists) > 1:
        raise A2SNError("%s: the graphs use different object lists" % path)
    if len({g.action for g in graphs}) != len(graphs):
        raise A2SNError("%s: several graphs for one action" % path)
    model = EvidenceModel(graphs, decision["smoothing"], decision["order_weight"], decision["duration_weight"],
                          decision["threshold"], list(object_lists.pop()), decision["burstiness"],
                          decision["pooled_kinds"])
    return model, {"rate_hz": float(decision["rate_hz"])}
