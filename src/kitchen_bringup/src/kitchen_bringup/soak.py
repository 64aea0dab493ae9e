"""Figures of the bench and soak runs (ROS-free): rate and latency of a topic; memory growth per process, rates and stalls of output
topics, and the frame accounting of each camera pipeline."""
import statistics
from dataclasses import dataclass, field

import numpy as np


def rss_kib(pid):
    """Resident memory of a process in KiB (Linux /proc), None when it is gone."""
    try:
        with open('/proc/%d/status' % pid) as status:
            for line in status:
                if line.startswith('VmRSS:'):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


def _growth(before, after):
    return None if not before or after is None else 100.0 * (after - before) / before


def memory_trend(samples):
    """[{minute, kib: {name: KiB}}] over the run -> {name: {first_kib, last_kib, growth_percent,
    floor_growth_percent}}: medians of the first and of the last third of the samples, since a
    camera manager's memory swings by a frame's clouds (7-14 MB) with whatever is in flight when
    it is sampled; and the same for the minima of the thirds, the floor a leak would raise
    (a peak the allocator keeps after frames in flight raises a median, not the floor)."""
    third = max(1, len(samples) // 3)
    out = {}
    for name in samples[0]['kib']:
        first = [s['kib'][name] for s in samples[:third] if s['kib'].get(name) is not None]
        last = [s['kib'][name] for s in samples[-third:] if s['kib'].get(name) is not None]
        before, after = (statistics.median(first) if first else None), (statistics.median(last) if last else None)
        out[name] = {'first_kib': before, 'last_kib': after, 'growth_percent': _growth(before, after),
                     'floor_growth_percent': _growth(min(first) if first else None, min(last) if last else None)}
    return out


@dataclass
class TopicCounter:
    """Arrival times (wall seconds) of one topic during the measured span."""
    arrivals: list = field(default_factory=list)

    def result(self, start, end):
        times = [start] + sorted(self.arrivals) + [end]
        return {'messages': len(self.arrivals), 'rate_hz': len(self.arrivals) / (end - start),
                'longest_silence_s': max(b - a for a, b in zip(times, times[1:]))}


def frame_accounting(inputs, stages):
    """A camera's frames at each of its stages, {stage: (processed, dropped as bad input)} as the
    stage counted them: every input frame is processed, dropped as bad input (the stage names
    why in /diagnostics), or not taken in: dropped by the queue policy (a stage busy with newer
    frames keeps queue_size) or cleared with the synchronizer queues when a looping bag starts
    over, at that stage or one before it."""
    return {'input_frames': inputs,
            'stages': {stage: {'processed': processed, 'dropped_bad_input': dropped,
                               'not_taken_in': max(0, inputs - processed - dropped)}
                       for stage, (processed, dropped) in stages.items()}}


def rate_and_latency(latencies_s, seconds):
    """Latencies (s) of the messages of one topic over a span -> rate and mean / p95 latency (ms)."""
    latencies = np.array(latencies_s, dtype=float) * 1e3
    return {'messages': len(latencies), 'rate_hz': len(latencies) / seconds,
            'latency_mean_ms': float(latencies.mean()) if len(latencies) else None,
            'latency_p95_ms': float(np.percentile(latencies, 95)) if len(latencies) else None}
