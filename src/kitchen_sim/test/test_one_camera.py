"""One camera rendered alone (a camera host of scripts/multihost) is the view the whole simulator renders."""
import numpy as np

from kitchen_sim.simulator import Simulator


def test_one_camera_alone_renders_the_same_view_and_no_ground_truth():
    sim = Simulator(seed=7, task='coffee')
    whole, alone = sim.frame(12.5), sim.frame(12.5, 'cam2')
    assert list(alone.views) == ['cam2'] and alone.truth is None
    np.testing.assert_array_equal(alone.views['cam2'].depth_mm, whole.views['cam2'].depth_mm)
    np.testing.assert_array_equal(alone.views['cam2'].bgr, whole.views['cam2'].bgr)
