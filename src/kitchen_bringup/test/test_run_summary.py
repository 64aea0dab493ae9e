"""The demo's scoring of a run against ground truth."""
import os
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'src'))
from kitchen_bringup.run_summary import RunSummary, SeenObject, inside  # noqa: E402

TABLE = [-1.0, 1.0, -0.4, 0.4, 0.85, 1.6]
MUG = SeenObject('mug', (0.1, 0.0, 0.95))
SUGAR = SeenObject('sugar', (0.3, 0.1, 0.95))
ON_SHELF = SeenObject('yogurt', (1.3, 0.0, 1.05))


def summary_with_truth():
    summary = RunSummary(region=TABLE)
    summary.set_truth_action('coffee', 10.0, 30.0)
    for t in range(0, 40):
        summary.add_truth(float(t), [MUG, SUGAR, ON_SHELF])
    return summary


def test_inside_region():
    assert inside((0.0, 0.0, 1.0), TABLE)
    assert not inside(ON_SHELF.position, TABLE)
    assert inside((5.0, 5.0, 5.0), None)


def test_objects_found_counts_labels_matched_within_distance():
    summary = summary_with_truth()
    summary.add_found(5.0, [SeenObject('mug', (0.12, 0.0, 0.95)), SeenObject('sugar', (0.5, 0.1, 0.95))])
    result = summary.objects_result()
    assert result['objects_true'] == 2  # the shelf object does not count
    assert result['objects_found'] == 1
    assert result['objects_missed'] == ['sugar']
    assert result['mean_frame_recall'] == pytest.approx(0.5)
    assert result['mean_position_error_m'] == pytest.approx(0.02)


def test_wrong_label_is_not_a_match():
    summary = summary_with_truth()
    summary.add_found(5.0, [SeenObject('nescafe', MUG.position)])
    assert summary.objects_result()['objects_found'] == 0
    assert summary.objects_result()['mean_frame_precision'] == 0.0


def test_edt_is_the_time_of_consistent_recognition_over_the_duration():
    summary = summary_with_truth()
    for t, name in [(12.0, ''), (14.0, 'coffee'), (16.0, 'cacao'), (20.0, 'coffee'), (25.0, 'coffee'), (29.0, '')]:
        summary.add_decision(t, name)
    result = summary.action_result()
    assert result['recognised_action'] == 'coffee'  # the first decision
    assert result['edt'] == pytest.approx((20.0 - 10.0) / 20.0)
    assert result['recognised_before_end']


def test_wrong_first_decision_is_not_correct():
    summary = summary_with_truth()
    summary.add_decision(15.0, 'cereals')
    result = summary.action_result()
    assert result['recognised_action'] == 'cereals'
    assert not result['correct']
    assert result['edt'] is None
    assert not result['recognised_before_end']


def test_no_decision_gives_empty_action():
    result = summary_with_truth().result()
    assert result['recognised_action'] == ''
    assert result['object_frames'] == 0
    assert result['max_object_gap_s'] is None


def test_longest_pause_between_object_frames():
    summary = summary_with_truth()
    for t in (1.0, 1.5, 2.0, 3.2, 3.5):
        summary.add_found(t, [MUG])
    assert summary.objects_result()['max_object_gap_s'] == pytest.approx(1.2)
