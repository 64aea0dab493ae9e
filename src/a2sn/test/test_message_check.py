import math

from a2sn.events import Observation
from a2sn.message_check import InputCheck

MUG = Observation("mug", (0.1, 0.0, 0.95), 0.9, 0.9)


def test_a_good_frame_is_taken_whole():
    verdict = InputCheck().check(10.0, "world", [MUG])
    assert verdict.observations == [MUG] and verdict.problems == [] and not verdict.restart


def test_empty_frames_and_labels_are_no_error():
    check = InputCheck()
    assert check.check(10.0, "world", []).observations == []
    nameless = Observation("", (0.1, 0.0, 0.95))
    assert check.check(11.0, "world", [nameless]).observations == [nameless]


def test_a_frame_in_another_frame_id_is_dropped():
    verdict = InputCheck("world").check(10.0, "nowhere_frame", [MUG])
    assert verdict.observations is None and verdict.problems == ["objects in frame 'nowhere_frame', not 'world'"]


def test_no_expected_frame_id_takes_any():
    assert InputCheck("").check(10.0, "nowhere_frame", [MUG]).observations == [MUG]


def test_a_huge_frame_is_dropped():
    verdict = InputCheck(max_objects=300).check(10.0, "world", [MUG] * 10000)
    assert verdict.observations is None
    assert verdict.problems == ["10000 objects, more than the limit of 300 (~max_objects)"]


def test_non_finite_objects_are_left_out_of_a_frame_that_is_taken():
    bad = [Observation("milk", (math.nan, 0.0, 0.95)), Observation("sugar", (0.1, math.inf, 0.95)),
           Observation("mug", (0.1, 0.0, 0.95), math.nan), Observation("cacao", (0.1, 0.0, 0.95), 1.0, math.nan)]
    verdict = InputCheck().check(10.0, "world", bad + [MUG])
    assert verdict.observations == [MUG]
    assert verdict.problems == ["object 0 ('milk') left out: its position is not finite",
                                "object 1 ('sugar') left out: its position is not finite",
                                "object 2 ('mug') left out: its confidence is not finite",
                                "object 3 ('cacao') left out: its height is not finite (pose or dimensions)"]


def test_a_repeated_stamp_is_dropped():
    check = InputCheck()
    check.check(10.0, "world", [MUG])
    verdict = check.check(10.0, "world", [MUG])
    assert verdict.observations is None and verdict.problems == ["stamp 10.000 repeats the last one"]


def test_a_stamp_slightly_back_is_out_of_order_and_dropped():
    check = InputCheck(restart_s=1.0)
    check.check(10.0, "world", [MUG])
    verdict = check.check(9.5, "world", [MUG])
    assert verdict.observations is None and verdict.problems == ["stamp 9.500 is 0.500 s behind the last one"]
    assert check.check(10.1, "world", [MUG]).observations == [MUG], "the last taken stamp still counts"


def test_a_stamp_far_back_restarts_the_recognition():
    check = InputCheck(restart_s=1.0)
    check.check(100.0, "world", [MUG])
    verdict = check.check(5.0, "world", [MUG])
    assert verdict.restart and verdict.observations == [MUG] and verdict.problems == []
    assert check.check(5.5, "world", [MUG]).observations == [MUG], "time runs on from the restart"


def test_a_non_finite_stamp_is_dropped():
    verdict = InputCheck().check(math.nan, "world", [MUG])
    assert verdict.observations is None and verdict.problems == ["stamp nan is not finite"]
