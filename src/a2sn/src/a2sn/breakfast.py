"""Converter from the Breakfast Actions sub-action segments to the labelled-sequences CSV.

Input: ``segments.csv`` with ``recording,person,camera,activity,segment,start_frame,end_frame``
rows (frames at 15 fps, end frame inclusive). Output rows ``sequence,action,object,event,
start_s,end_s,person,split``:
- one camera per performance (person x task): several cameras filmed the same performance,
  and keeping more than one would put the same performance in training and test. The camera
  kept is the first of CAMERA_ORDER that filmed it (the dataset's own order, cam01 first:
  a fixed rule that does not look at the labels);
- each sub-action becomes the event of the package's ``data/breakfast_mapping.yaml``
  (``<object> present`` from the take until the recording ends, ``<object> moving`` for the
  sub-action's duration); ``SIL`` is dropped; touching or overlapping intervals of one event
  are merged (cutting then squeezing the orange is one handling of it);
- ``split`` is the standard person group (PERSON_SPLITS) and ``person`` the person, so that
  ``--leave-one-group-out split`` is the standard protocol.
"""
import csv
import os
import re

from .errors import A2SNError
from .kscgr import merge_intervals
from .objects import PRESENT, KitchenObjects, parse_kind
from .sequences import Sequence, write_labelled_csv
from .yaml_files import load_yaml

FPS = 15.0
SILENCE = "SIL"
CAMERA_ORDER = ("cam01", "cam02", "webcam01", "webcam02", "stereo01")
#: The standard protocol's four person groups (train on three, test on the fourth).
PERSON_SPLITS = (("P03-P15", 3, 15), ("P16-P28", 16, 28), ("P29-P41", 29, 41), ("P42-P54", 42, 54))
MAPPING_FILE = os.path.join(os.path.dirname(__file__), "..", "..", "data", "breakfast_mapping.yaml")
COLUMNS = ("recording", "person", "camera", "activity", "segment", "start_frame", "end_frame")
PERSON = re.compile(r"^P(\d+)$")


def load_mapping(path=MAPPING_FILE):
    """{sub-action: (object, kind)} from the mapping YAML (``sub_action: <object> present|moving``)."""
    doc = load_yaml(path)
    if not isinstance(doc, dict) or not doc:
        raise A2SNError("%s: expected a mapping of sub-action to '<object> present|moving'" % path)
    mapping = {}
    for segment, value in doc.items():
        parts = value.split() if isinstance(value, str) else []
        if len(parts) != 2:
            raise A2SNError("%s: %s: expected '<object> present|moving', got %r" % (path, segment, value))
        try:
            mapping[str(segment)] = (parts[0], parse_kind(parts[1]))
        except A2SNError as e:
            raise A2SNError("%s: %s: %s" % (path, segment, e)) from None
    return mapping


def person_split(person):
    """The standard group of a person id such as ``P17``."""
    match = PERSON.match(person)
    number = int(match.group(1)) if match else -1
    for name, first, last in PERSON_SPLITS:
        if first <= number <= last:
            return name
    raise A2SNError("person %r is in none of the groups %s" % (person, ", ".join(n for n, _, _ in PERSON_SPLITS)))


def read_segments(path):
    """segments.csv -> {(person, activity): {camera: [(segment, start_s, end_s)]}}."""
    performances = {}
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.DictReader(f)
            missing = [c for c in COLUMNS if c not in (reader.fieldnames or ())]
            if missing:
                raise A2SNError("%s: missing column(s): %s" % (path, ", ".join(missing)))
            for line, row in enumerate(reader, 2):
                try:
                    start, end = int(row["start_frame"]), int(row["end_frame"])
                except (TypeError, ValueError):
                    raise A2SNError("%s line %d: frames must be integers" % (path, line)) from None
                if start < 0 or end < start:
                    raise A2SNError("%s line %d: need 0 <= start_frame <= end_frame" % (path, line))
                key = (row["person"].strip(), row["activity"].strip())
                cameras = performances.setdefault(key, {})
                cameras.setdefault(row["camera"].strip(), []).append(
                    (row["segment"].strip(), start / FPS, (end + 1) / FPS))
    except OSError as e:
        raise A2SNError("%s: cannot read: %s" % (path, e.strerror)) from None
    except UnicodeDecodeError as e:
        raise A2SNError("%s: not UTF-8 text (byte %d)" % (path, e.start)) from None
    if not performances:
        raise A2SNError("%s: no segments" % path)
    return performances


def chosen_camera(cameras):
    """The first camera of CAMERA_ORDER that filmed the performance (others after, by name)."""
    rank = {c: i for i, c in enumerate(CAMERA_ORDER)}
    return min(cameras, key=lambda c: (rank.get(c, len(rank)), c))


def performance_events(segments, mapping):
    """[(segment, start, end)] of one camera -> {(object, kind): merged [(start, end)]}."""
    unknown = sorted({s for s, _, _ in segments if s != SILENCE and s not in mapping})
    if unknown:
        raise A2SNError("sub-action(s) not in the mapping file: %s" % ", ".join(unknown))
    end_of_recording = max(end for segment, _, end in segments if segment != SILENCE)
    events = {}
    for segment, start, end in segments:
        if segment == SILENCE:
            continue
        key = mapping[segment]
        events.setdefault(key, []).append((start, end_of_recording if key[1] == PRESENT else end))
    return {key: merge_intervals(intervals) for key, intervals in events.items()}


def convert(in_dir, mapping_path=MAPPING_FILE):
    """``in_dir``/segments.csv -> (KitchenObjects, [Sequence]), one sequence per performance."""
    mapping = load_mapping(mapping_path)
    performances = read_segments(os.path.join(in_dir, "segments.csv"))
    converted = []
    for (person, activity), cameras in sorted(performances.items()):
        camera = chosen_camera(cameras)
        segments = cameras[camera]
        if all(s == SILENCE for s, _, _ in segments):
            continue  # nothing but silence: no event to recognise from
        converted.append(("%s_%s_%s" % (person, camera, activity), activity,
                          {"person": person, "split": person_split(person)}, performance_events(segments, mapping)))
    objects = KitchenObjects(sorted({obj for *_, events in converted for obj, _ in events}))
    sequences = [Sequence(name, activity, [(objects.event_id(obj, kind), s, e)
                                           for (obj, kind), intervals in events.items() for s, e in intervals], attrs)
                 for name, activity, attrs, events in converted]
    return objects, sequences


def convert_to_csv(in_dir, out_path, mapping_path=MAPPING_FILE):
    objects, sequences = convert(in_dir, mapping_path)
    write_labelled_csv(out_path, sequences, objects, extra_columns=("person", "split"))
    return objects, sequences
