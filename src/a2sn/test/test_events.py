import pytest

from a2sn.errors import A2SNError
from a2sn.events import EventExtractor, Observation

OBJECTS = ["cereals", "cacao", "sugar", "coffee", "yogurt", "milk", "bowl", "spoon", "mug"]
MUG = 91


def extractor(**kw):
    return EventExtractor(OBJECTS, labels={"nescafe": "coffee"}, confirm_frames=2, lost_s=1.0,
                          move_m=0.05, lift_m=0.03, still_m=0.02, still_s=1.0, **kw)


def play(ex, frames, dt=0.2):
    """frames: list of lists of (label, (x, y, z)); returns the active events after each frame."""
    return [ex.update(i * dt, [Observation(l, p) for l, p in frame]) for i, frame in enumerate(frames)]


AT_REST = [("mug", (0.5, 0.5, 0.8))]


def test_present_needs_confirmation_frames():
    out = play(extractor(), [AT_REST, AT_REST, AT_REST])
    assert out == [[], [MUG], [MUG]]


def test_one_spurious_detection_creates_no_event():
    assert play(extractor(), [AT_REST, [], [], []]) == [[], [], [], []]


def test_one_missed_detection_does_not_erase_the_event():
    out = play(extractor(), [AT_REST, AT_REST, [], AT_REST, AT_REST])
    assert all(MUG in o for o in out[1:])


def test_object_lost_for_longer_than_lost_s_is_no_longer_present():
    out = play(extractor(), [AT_REST] * 2 + [[]] * 7)  # unseen from 0.4 s, lost after 1.0 s
    assert out[5] == [MUG] and out[-1] == []


def test_lifting_makes_the_object_move_until_it_rests_again():
    lifted = [("mug", (0.5, 0.5, 0.9))]
    moved_down = [("mug", (0.7, 0.5, 0.8))]
    out = play(extractor(), [AT_REST] * 3 + [lifted] * 3 + [moved_down] * 8)
    assert out[3] == [MUG]  # one displaced frame is not yet moving
    assert out[4] == [MUG, MUG + 1]
    assert out[-1] == [MUG]  # still for 1 s at the new place
    assert MUG + 1 in out[8]


def test_small_jitter_is_not_moving():
    jitter = [[("mug", (0.5 + 0.01 * (i % 2), 0.5, 0.8))] for i in range(10)]
    assert all(o in ([], [MUG]) for o in play(extractor(), jitter))


def test_labels_are_mapped_and_unknown_labels_ignored():
    out = play(extractor(), [[("nescafe", (0, 0, 0)), ("unknown", (1, 1, 1)), ("", (2, 2, 2))]] * 2)
    assert out[-1] == [41]


def test_low_confidence_detections_are_ignored():
    ex = extractor(min_confidence=0.5)
    for t in range(3):
        ex.update(t * 0.2, [Observation("mug", (0, 0, 0), confidence=0.2)])
    assert ex.active == []


def test_label_to_unknown_object_is_a_configuration_error():
    with pytest.raises(A2SNError, match="unknown object 'tea'"):
        EventExtractor(OBJECTS, labels={"lipton": "tea"})


def test_expire_drops_objects_when_frames_stop_arriving():
    ex = extractor()
    play(ex, [AT_REST] * 3)
    assert ex.expire(0.4 + 0.5) == [MUG]
    assert ex.expire(0.4 + 1.5) == []


TABLE = [0.0, 1.0, 0.0, 1.0, 0.7, 1.5]


def test_objects_outside_the_table_region_are_not_present():
    on_shelf = [("mug", (1.3, 0.5, 1.05))]
    assert play(extractor(region=TABLE), [on_shelf] * 3) == [[], [], []]


def test_objects_inside_the_table_region_are_present():
    assert play(extractor(region=TABLE), [AT_REST] * 3) == [[], [MUG], [MUG]]


@pytest.mark.parametrize("region", [[0, 1, 0, 1, 0], [0, 1, 1, 0, 0, 1], ["a", 1, 0, 1, 0, 1], 3])
def test_malformed_region_is_a_configuration_error(region):
    with pytest.raises(A2SNError, match="region"):
        extractor(region=region)


def play_boxes(ex, frames, dt=0.2):
    """frames: lists of (label, (x, y, z), bottom_z); the active events after each frame."""
    return [ex.update(i * dt, [Observation(l, p, 1.0, b) for l, p, b in frame]) for i, frame in enumerate(frames)]


TABLE_Z = 0.75
RESTING = [("mug", (0.5, 0.5, 0.8), 0.755)]
ARM_OVER_TABLE = [("mug", (0.5, 0.5, 1.0), 0.9)]  # a cluster floating 15 cm above the table top


def test_with_a_table_top_only_resting_objects_become_present():
    assert play_boxes(extractor(support_z=TABLE_Z), [ARM_OVER_TABLE] * 4) == [[]] * 4
    assert play_boxes(extractor(support_z=TABLE_Z), [RESTING] * 2) == [[], [MUG]]


def test_a_present_object_lifted_off_the_table_is_tracked_as_moving():
    out = play_boxes(extractor(support_z=TABLE_Z), [RESTING] * 2 + [ARM_OVER_TABLE] * 3)
    assert out[1] == [MUG] and out[-1] == [MUG, MUG + 1]


def test_without_a_table_top_floating_objects_are_present():
    assert play_boxes(extractor(), [ARM_OVER_TABLE] * 2) == [[], [MUG]]


def test_non_positive_support_tolerance_is_a_configuration_error():
    with pytest.raises(A2SNError, match="positive"):
        extractor(support_z=TABLE_Z, support_m=0)
