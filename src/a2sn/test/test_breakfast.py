import csv
import os

import pytest

from conftest import PACKAGE, shared_data
from a2sn.breakfast import convert, convert_to_csv, load_mapping, person_split
from a2sn.errors import A2SNError
from a2sn.sequences import load_labelled_sequences

HEADER = "recording,person,camera,activity,segment,start_frame,end_frame\n"

def performance(person, camera, activity, segments):
    """segments.csv rows of one recording: (sub-action, start frame, end frame) each."""
    recording = "%s_%s_%s_%s" % (person, camera, person, activity)
    return "".join("%s,%s,%s,%s,%s,%d,%d\n" % (recording, person, camera, activity, name, start, end)
                   for name, start, end in segments)


# P16 made tea, filmed by two cameras whose annotations differ slightly; P30 made juice.
SEGMENTS = HEADER + performance("P16", "webcam01", "tea", [
    ("SIL", 0, 9), ("take_cup", 10, 39), ("add_teabag", 40, 69), ("pour_water", 70, 149), ("SIL", 150, 164)]) \
    + performance("P16", "cam01", "tea", [
        ("take_cup", 0, 29), ("add_teabag", 30, 59), ("pour_water", 60, 149), ("stir_tea", 150, 179),
        ("SIL", 180, 194)]) \
    + performance("P30", "cam02", "juice", [
        ("take_knife", 0, 14), ("cut_orange", 15, 44), ("squeeze_orange", 45, 89), ("pour_juice", 90, 104)])


@pytest.fixture
def breakfast_dir(tmp_path):
    (tmp_path / "segments.csv").write_text(SEGMENTS)
    return str(tmp_path)


def events(sequence, objects):
    return sorted((objects.event_name(iv.event), round(iv.start, 3), round(iv.end, 3)) for iv in sequence.intervals)


def test_one_camera_per_performance_cam01_first(breakfast_dir):
    _, sequences = convert(breakfast_dir)
    assert [s.name for s in sequences] == ["P16_cam01_tea", "P30_cam02_juice"]


def test_sub_actions_become_object_events_and_silence_is_dropped(breakfast_dir):
    objects, sequences = convert(breakfast_dir)
    # frames at 15 fps, end frame inclusive; a taken object stays present until the last sub-action ends
    assert events(sequences[0], objects) == [("cup present", 0.0, 12.0), ("kettle moving", 4.0, 10.0),
                                             ("spoon moving", 10.0, 12.0), ("teabag moving", 2.0, 4.0)]


def test_touching_intervals_of_one_event_merge_and_no_verb_is_an_object(breakfast_dir):
    objects, sequences = convert(breakfast_dir)
    assert events(sequences[1], objects) == [("knife present", 0.0, 7.0), ("orange moving", 1.0, 6.0),
                                             ("squeezer moving", 6.0, 7.0)]
    assert objects.names == ["cup", "kettle", "knife", "orange", "spoon", "squeezer", "teabag"]


def test_person_and_split_are_columns(breakfast_dir, tmp_path):
    out = str(tmp_path / "out.csv")
    convert_to_csv(breakfast_dir, out)
    _, (seqs,) = load_labelled_sequences(out)
    assert [(s.action, s.attributes["person"], s.attributes["split"]) for s in seqs] == [
        ("tea", "P16", "P16-P28"), ("juice", "P30", "P29-P41")]


def test_person_splits_are_the_standard_four():
    assert [person_split(p) for p in ("P03", "P15", "P16", "P41", "P42", "P54")] == [
        "P03-P15", "P03-P15", "P16-P28", "P29-P41", "P42-P54", "P42-P54"]
    with pytest.raises(A2SNError, match="P55"):
        person_split("P55")


def test_unmapped_sub_action_is_named(tmp_path):
    (tmp_path / "segments.csv").write_text(HEADER + "r,P16,cam01,tea,juggle_cups,0,9\n")
    with pytest.raises(A2SNError, match="juggle_cups"):
        convert(str(tmp_path))


MALFORMED_MAPPINGS = {"no kind": ("take_cup: cup\n", "present|moving"),
                      "unknown kind": ("take_cup: cup sleeping\n", "take_cup"),
                      "a list": ("- take_cup\n", "expected a mapping")}


@pytest.mark.parametrize("case", sorted(MALFORMED_MAPPINGS))
def test_malformed_mapping_is_refused(tmp_path, case):
    text, problem = MALFORMED_MAPPINGS[case]
    (tmp_path / "mapping.yaml").write_text(text)
    with pytest.raises(A2SNError, match=problem):
        load_mapping(str(tmp_path / "mapping.yaml"))


def test_shipped_mapping_covers_every_sub_action_of_the_dataset():
    mapping = load_mapping()
    with open(shared_data("activity", "breakfast", "mapping_bf.txt")) as f:
        names = [line.split()[1] for line in f if line.strip()]
    assert sorted(set(names) - {"SIL"}) == sorted(mapping)


def test_real_breakfast_converts_to_the_shipped_csv(tmp_path):
    out = str(tmp_path / "breakfast.csv")
    _, sequences = convert_to_csv(shared_data("activity", "breakfast"), out)
    assert len(sequences) == 383
    assert len({(s.attributes["person"], s.action) for s in sequences}) == 383
    with open(out) as a, open(os.path.join(PACKAGE, "data", "breakfast_sequences.csv")) as b:
        assert list(csv.reader(a)) == list(csv.reader(b))
