"""The simulated kitchen as a whole: scene, cameras, task timeline; one call renders a frame."""
import collections

import numpy as np

from .camera import load_cameras
from .config import DEFAULT_CAMERAS, DEFAULT_KITCHEN, load_yaml
from .ground_truth import frame_truth
from .noise import NoiseModel
from .person import Person
from .render import Shading, pixel_rays, render_view
from .scene import Kitchen
from .tasks import build_timeline

NOISE_STREAM, ILLUMINATION_STREAM = 3, 4   # rng streams (see camera.CALIBRATION_STREAM)

Frame = collections.namedtuple('Frame', 'time state views truth')
"""state: tasks.SceneState; views: {camera name: render.View}; truth: ground_truth.FrameTruth."""


class Simulator:
    """Everything is a function of (seed, time): frames can be rendered in any order."""

    def __init__(self, seed=0, task='static', kitchen=DEFAULT_KITCHEN, cameras=DEFAULT_CAMERAS,
                 master_sequences=None, clean=None, camera_count=None, sequence_count=3, objects=None):
        self.seed = int(seed)
        self.task = task
        self.kitchen = Kitchen(kitchen)
        self.cameras = load_cameras(cameras, self.seed, camera_count)
        self.noise = NoiseModel(load_yaml(cameras).section('noise', required=False), clean)
        self.timeline = build_timeline(self.kitchen, task, self.seed, master_sequences, sequence_count, objects)
        self.person = Person(self.kitchen.person)
        self.shading = Shading()
        self.phases = np.random.default_rng([self.seed, ILLUMINATION_STREAM]).uniform(0, 2 * np.pi, 3)
        intr = self.cameras[0].intrinsics
        self._rays = pixel_rays(intr)
        self._radius = self.noise.border_radius(intr)
        self._labels = [obj.label for obj in self.kitchen.objects]

    @property
    def duration(self):
        return self.timeline.duration

    def primitives(self, state):
        prims = list(self.kitchen.scenery)
        for obj in self.kitchen.objects:
            prims.extend(obj.primitives(state.objects[obj.name]))
        if state.hand is not None:
            prims.extend(self.person.primitives(state.hand))
        return prims

    def render(self, camera_index, state, prims=None):
        """The View of one camera at the state's time."""
        camera = self.cameras[camera_index]
        rng = np.random.default_rng([self.seed, NOISE_STREAM, camera_index, int(round(state.time * 1e6))])
        gain = self.noise.illumination(state.time, self.phases)
        return render_view(camera, prims if prims is not None else self.primitives(state), self.noise, rng, gain,
                           self.shading, self._rays, self._radius, self._labels)

    def frame(self, t, only=None):
        """only: the name of the one camera to render (a camera host's own); the ground truth then
        is None, since visibility needs every view."""
        state = self.timeline.state(t)
        prims = self.primitives(state)
        views = {camera.name: self.render(i, state, prims) for i, camera in enumerate(self.cameras)
                 if only in (None, camera.name)}
        truth = frame_truth(self.kitchen, state, self.cameras, views) if only is None else None
        return Frame(t, state, views, truth)
