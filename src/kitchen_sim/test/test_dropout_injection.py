import pytest

from kitchen_sim.config import ConfigError
from kitchen_sim.faults import Dropout

CAMERAS = ['cam1', 'cam2', 'cam3']


def test_dropout_silences_only_its_camera_within_its_span():
    dropout = Dropout({'camera': 'cam2', 'from_s': 10, 'to_s': 20}, CAMERAS)
    assert [dropout.silences('cam2', t) for t in (9.9, 10.0, 19.9, 20.0)] == [False, True, True, False]
    assert not dropout.silences('cam1', 15.0)


@pytest.mark.parametrize('spec', [{'camera': 'cam9', 'from_s': 1, 'to_s': 2}, {'camera': 'cam1', 'from_s': 2, 'to_s': 1},
                                  {'camera': 'cam1', 'from_s': 'x', 'to_s': 2}, {'camera': 'cam1'}, 'cam1'])
def test_malformed_dropout_is_a_configuration_error(spec):
    with pytest.raises(ConfigError, match='dropout'):
        Dropout(spec, CAMERAS)
