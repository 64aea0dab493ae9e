import numpy as np
import pytest

from conftest import MASTER_SEQUENCES, PACKAGE, sequence
from a2sn.errors import A2SNError
from a2sn.confusion_matrix import LOST, load_confusion
from a2sn.event_noise import EventNoise
from a2sn.objects import KitchenObjects
from a2sn.sequences import load_master_sequences

THESIS_CONFUSION = PACKAGE + "/config/thesis_confusion.yaml"


def long_sequence(n=2000):
    return sequence([11, 21, 31, 12] * (n // 4))


def test_noise_is_deterministic_for_a_seed_and_leaves_the_input_alone():
    seq = long_sequence(200)
    noise = EventNoise(drop=0.3, spurious=0.3, spurious_objects=[1, 2, 3, 4])
    a = noise.apply(seq, np.random.default_rng(5))
    b = noise.apply(seq, np.random.default_rng(5))
    c = noise.apply(seq, np.random.default_rng(6))
    assert a.intervals == b.intervals and a.intervals != c.intervals
    assert len(seq.intervals) == 200


def test_drop_probability_is_respected():
    seq = long_sequence()
    kept = len(EventNoise(drop=0.2).apply(seq, np.random.default_rng(0)).intervals)
    # binomial(2000, 0.8): sd ~ 18; 5 sd either side
    assert abs(kept - 1600) < 90


def test_spurious_events_are_other_objects_of_the_same_kind_over_the_same_interval():
    seq = long_sequence()
    noisy = EventNoise(spurious=0.25, spurious_objects=[1, 2, 3, 9]).apply(seq, np.random.default_rng(0))
    extra = len(noisy.intervals) - len(seq.intervals)
    assert abs(extra - 500) < 100  # binomial(2000, 0.25), sd ~ 19
    originals = {(iv.start, iv.end): iv.event for iv in seq.intervals}
    for iv in noisy.intervals:
        original = originals[(iv.start, iv.end)]
        assert iv.event % 10 == original % 10 and iv.event // 10 in {1, 2, 3, 9}


def test_confusion_swaps_objects_by_the_matrix_rows(tmp_path):
    objects = KitchenObjects(["a", "b", "c"])
    path = tmp_path / "c.yaml"
    path.write_text("labels: [a, b, c]\nmatrix: [[0.7, 0.3, 0], [0, 1, 0], [0, 0, 1]]\n")
    noise = EventNoise(confusion=load_confusion(str(path), objects))
    noisy = noise.apply(sequence([11] * 4000 + [22] * 100), np.random.default_rng(0))
    events = [iv.event for iv in noisy.intervals]
    assert abs(events.count(21) - 1200) < 150 and events.count(11) + events.count(21) == 4000
    assert events.count(22) == 100 and 31 not in events  # b is never confused


def test_thesis_confusion_maps_brands_to_objects_and_averages_their_rows():
    objects, _ = load_master_sequences(MASTER_SEQUENCES)
    confusion = load_confusion(THESIS_CONFUSION, objects)
    cacao, coffee, milk = (objects[n].id for n in ("cacao", "coffee", "milk"))
    targets, p = confusion[cacao]
    as_dict = dict(zip(targets.tolist(), p))
    # colacao -> nescafe 0.98, mug 0.02; nesquik -> nesquik 0.97, marcillacafe 0.03, nescafe 0.01 (sum 1.01)
    assert as_dict[cacao] == pytest.approx(0.97 / 1.01 / 2)
    assert as_dict[coffee] == pytest.approx((0.98 + 0.04 / 1.01) / 2)
    assert dict(zip(*confusion[milk]))[coffee] == pytest.approx((0.0 + 0.67 / 1.01) / 2)  # lletnostra, pascual
    assert objects["cereals"].id not in confusion


def test_predicted_unknown_object_loses_the_event(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text("labels: [a, ghost]\nmatrix: [[0, 1], [0, 1]]\n")
    confusion = load_confusion(str(path), KitchenObjects(["a"]))
    assert confusion[1][0].tolist() == [LOST, 1] and confusion[1][1].tolist() == [1.0, 0.0]
    noisy = EventNoise(confusion=confusion).apply(sequence([11, 11]), np.random.default_rng(0))
    assert noisy.intervals == []


@pytest.mark.parametrize("text, message", [("labels: [a]\n", "needs 'labels' and 'matrix'"),
                                           ("labels: [a, b]\nmatrix: [[1, 0]]\n", "must be 2 x 2"),
                                           ("labels: [x]\nmatrix: [[1]]\n", "none of its objects")])
def test_bad_confusion_files_are_refused(tmp_path, text, message):
    path = tmp_path / "c.yaml"
    path.write_text(text)
    with pytest.raises(A2SNError, match=message):
        load_confusion(str(path), KitchenObjects(["a", "b"]))


def test_probabilities_outside_0_1_are_refused():
    with pytest.raises(A2SNError, match="probability"):
        EventNoise(drop=1.5)
