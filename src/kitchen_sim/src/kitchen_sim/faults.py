"""Faults the simulator can inject into what it publishes (ROS-free)."""
from .config import ConfigError


class Dropout:
    """One camera silent over a span of scene time (the ~dropout parameter)."""

    def __init__(self, spec, cameras):
        try:
            self.camera, self.start, self.end = str(spec['camera']), float(spec['from_s']), float(spec['to_s'])
        except (TypeError, KeyError, ValueError):
            raise ConfigError('~dropout must be {camera: NAME, from_s: T0, to_s: T1}, got %r' % (spec,))
        if self.camera not in cameras or self.end <= self.start:
            raise ConfigError('~dropout: camera %r must be one of %s and from_s < to_s' % (self.camera, cameras))

    def silences(self, camera, t):
        return camera == self.camera and self.start <= t < self.end
