"""centre_error_by_visibility: evaluate_segmentation's per-object offsets grouped by the sidecars' visibility."""
import json

import pytest

from kitchen_sim.centre_error import band_of, centre_errors_by_visibility, main


def write(path, data):
    path.write_text(json.dumps(data))
    return str(path)


def scenes(tmp_path):
    write(tmp_path / 'a.json', {'objects': [{'id': 2, 'visibility': 1.0}, {'id': 3, 'visibility': 0.3},
                                            {'id': 4, 'visibility': 0.6}]})
    return {'scenes': [{'name': 'a', 'objects': [
        {'id': 2, 'best_iou': 0.9, 'centre_offset_m': [0.003, 0.004, 0.0]},   # 5 mm, seen whole
        {'id': 3, 'best_iou': 0.7, 'centre_offset_m': [0.0, 0.0, 0.02]},      # 20 mm, mostly hidden
        {'id': 4, 'best_iou': 0.2}]}]}                                         # not matched: no offset


def test_matched_objects_fall_into_their_visibility_band(tmp_path):
    bands = centre_errors_by_visibility(scenes(tmp_path), str(tmp_path))
    assert [b['objects'] for b in bands] == [1, 0, 0, 1]
    assert bands[0]['mean_centre_error_m'] == pytest.approx(0.02)
    assert bands[1]['mean_centre_error_m'] is None
    assert bands[3]['mean_centre_error_m'] == pytest.approx(0.005)


def test_band_edges():
    assert band_of(0.0) == 0 and band_of(0.5) == 1 and band_of(0.95) == 3 and band_of(1.0) == 3
    with pytest.raises(ValueError):
        band_of(1.2)


def test_the_command_writes_json_and_refuses_a_missing_sidecar(tmp_path, capsys):
    run = write(tmp_path / 'run.json', scenes(tmp_path))
    out = tmp_path / 'bands.json'
    assert main(['--run', run, '--scenes', str(tmp_path), '--json', str(out)]) == 0
    assert json.loads(out.read_text())['bands'][3]['objects'] == 1
    assert '5.0 mm' in capsys.readouterr().out
    with pytest.raises(SystemExit) as stop:
        main(['--run', run, '--scenes', str(tmp_path / 'elsewhere')])
    assert stop.value.code == 2
    assert 'sidecar' in capsys.readouterr().err
