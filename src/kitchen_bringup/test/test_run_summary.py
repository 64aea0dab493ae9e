"""The demo's scoring of a run against ground truth, and evaluate-system's summary of runs."""
import json
import os
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'src'))
from kitchen_bringup.run_summary import (RunSummary, SeenObject, inside, main, summarise_runs,  # noqa: E402
                                         summary_lines)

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


def run_result(action, recognised, edt, found=5, true=6, recall=0.8, precision=0.9):
    """One scripts/demo result as RunSummary.result() writes it."""
    return {'true_action': action, 'recognised_action': recognised, 'correct': recognised == action,
            'edt': edt, 'recognised_before_end': edt is not None and edt < 1.0, 'objects_found': found,
            'objects_true': true, 'mean_frame_recall': recall, 'mean_frame_precision': precision}


def test_summarise_runs_counts_an_unrecognised_run_as_full_edt():
    summary = summarise_runs([run_result('coffee', 'coffee', 0.2), run_result('cacao', 'cereals', None),
                              run_result('cereals', 'cereals', 0.4, recall=None)])
    assert summary['runs'] == 3
    assert summary['right_first_decision'] == 2 and summary['right_and_held_to_the_end'] == 2
    assert summary['mean_edt_all_runs'] == pytest.approx((0.2 + 1.0 + 0.4) / 3)
    assert summary['mean_edt_right_runs'] == pytest.approx(0.3)
    assert summary['objects_found'] == 15 and summary['objects_true'] == 18
    assert summary['mean_frame_recall'] == pytest.approx(1.6 / 3)   # a run without frames counts 0
    assert [r['recognised_action'] for r in summary['per_run']] == ['coffee', 'cereals', 'cereals']


def test_summarise_runs_without_a_right_run_has_no_right_mean():
    summary = summarise_runs([run_result('coffee', '', None)])
    assert summary['mean_edt_right_runs'] is None and summary['mean_edt_all_runs'] == 1.0
    assert summary_lines(summary, 'out.json')[0].split() == ['coffee', '->', 'none', 'EDT', '-', 'objects', '5/6']


def test_summarise_nothing_is_an_error():
    with pytest.raises(ValueError):
        summarise_runs([])


def test_main_writes_the_summary_and_prints_one_line_per_run(tmp_path, capsys):
    paths = []
    for k, run in enumerate([run_result('coffee', 'coffee', 0.25), run_result('cacao', 'cacao', 0.5)]):
        paths.append(tmp_path / ('run%d.json' % k))
        paths[-1].write_text(json.dumps(run))
    out = tmp_path / 'summary.json'
    assert main([str(out)] + [str(p) for p in paths]) == 0
    assert json.loads(out.read_text())['right_and_held_to_the_end'] == 2
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 3 and 'EDT 25.0 %' in lines[0]
    assert lines[2].startswith('evaluate-system: right first decision 2/2, right and held to the end 2/2, '
                               'mean EDT 37.5 %')


def test_main_names_a_broken_run_file_in_one_line(tmp_path, capsys):
    broken = tmp_path / 'run.json'
    broken.write_text('{"true_action": "coffee"')
    assert main([str(tmp_path / 'summary.json'), str(broken)]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith('run_summary: JSONDecodeError')
    assert not (tmp_path / 'summary.json').exists()
