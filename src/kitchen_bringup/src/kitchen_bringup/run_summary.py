"""Scores one whole-system run against the simulator's ground truth (ROS-free).

The demo feeds it every fused object frame, every ground-truth object frame, every
action decision and the ground-truth action; ``result()`` gives the summary that
``scripts/demo`` prints and writes as JSON. ``summarise_runs`` combines several of them
for ``scripts/evaluate-system`` (``python3 -m kitchen_bringup.run_summary OUT RUN...``).
"""
import json
import math
import sys
from dataclasses import dataclass, field


@dataclass
class SeenObject:
    label: str
    position: tuple  # world x, y, z, metres
    visible: bool = True  # ground truth: some camera sees it


def inside(position, region):
    """True when position lies in region [min_x, max_x, min_y, max_y, min_z, max_z] (None: everywhere)."""
    return region is None or all(low <= c <= high for c, low, high in zip(position, region[0::2], region[1::2]))


@dataclass
class RunSummary:
    """Accumulates a run. Objects match when their labels are equal and centres closer than match_m."""
    region: list = None
    match_m: float = 0.05
    truth_action: str = ''
    truth_start: float = None
    truth_end: float = None
    _truth_frames: list = field(default_factory=list)   # (t, [SeenObject]) on the table and visible
    _found_frames: list = field(default_factory=list)   # (t, [SeenObject])
    _decisions: list = field(default_factory=list)      # (t, recognised or '')

    def set_truth_action(self, action, start, end):
        if action and not self.truth_action:
            self.truth_action, self.truth_start, self.truth_end = action, start, end

    def add_truth(self, stamp, objects):
        on_table = [o for o in objects if o.visible and inside(o.position, self.region)]
        self._truth_frames.append((stamp, on_table))

    def add_found(self, stamp, objects):
        self._found_frames.append((stamp, list(objects)))

    def add_decision(self, stamp, recognised):
        self._decisions.append((stamp, recognised))

    def _truth_at(self, stamp):
        """The ground-truth frame nearest in time to stamp."""
        return min(self._truth_frames, key=lambda frame: abs(frame[0] - stamp))[1] if self._truth_frames else []

    def _match(self, truth, found):
        """Greedy label-and-distance matching: [(truth object, found object, distance)]."""
        pairs, used = [], set()
        for true_object in truth:
            best, best_distance = None, self.match_m
            for index, candidate in enumerate(found):
                distance = math.dist(true_object.position, candidate.position)
                if index not in used and candidate.label == true_object.label and distance <= best_distance:
                    best, best_distance = index, distance
            if best is not None:
                used.add(best)
                pairs.append((true_object, found[best], best_distance))
        return pairs

    def objects_result(self):
        true_labels, found_labels = set(), set()
        recalls, precisions, errors = [], [], []
        for stamp, found in self._found_frames:
            truth = self._truth_at(stamp)
            pairs = self._match(truth, found)
            true_labels.update(o.label for o in truth)
            found_labels.update(t.label for t, _, _ in pairs)
            if truth:
                recalls.append(len(pairs) / len(truth))
            if found:
                precisions.append(len(pairs) / len(found))
            errors.extend(distance for _, _, distance in pairs)
        mean = lambda values: sum(values) / len(values) if values else None
        return {'objects_true': len(true_labels), 'objects_found': len(found_labels & true_labels),
                'objects_missed': sorted(true_labels - found_labels), 'mean_frame_recall': mean(recalls),
                'mean_frame_precision': mean(precisions), 'mean_position_error_m': mean(errors),
                'object_frames': len(self._found_frames), 'max_object_gap_s': self.max_object_gap_s()}

    def max_object_gap_s(self):
        """Longest time between two consecutive fused object frames (by stamp), None below two frames."""
        stamps = sorted(stamp for stamp, _ in self._found_frames)
        return max((b - a for a, b in zip(stamps, stamps[1:])), default=None)

    def action_result(self):
        first = next(((t, name) for t, name in self._decisions if name), (None, ''))
        # Consistent recognition: from the last switch to the true action that was never undone.
        consistent_since = None
        for stamp, name in self._decisions:
            if name == self.truth_action and self.truth_action:
                consistent_since = stamp if consistent_since is None else consistent_since
            elif name:
                consistent_since = None
        edt = None
        if consistent_since is not None and self.truth_end is not None and self.truth_end > self.truth_start:
            edt = max(0.0, consistent_since - self.truth_start) / (self.truth_end - self.truth_start)
        return {'true_action': self.truth_action, 'recognised_action': first[1],
                'first_decision_s': None if first[0] is None else first[0] - (self.truth_start or 0.0),
                'correct': bool(first[1]) and first[1] == self.truth_action,
                'edt': edt, 'recognised_before_end': edt is not None and edt < 1.0,
                'task_duration_s': None if self.truth_end is None else self.truth_end - self.truth_start}

    def result(self):
        return {**self.action_result(), **self.objects_result()}


def summarise_runs(runs):
    """The figures of scripts/evaluate-system over several runs' result() dictionaries."""
    if not runs:
        raise ValueError('no runs to summarise')
    right = [r for r in runs if r['correct'] and r['recognised_before_end']]
    # A run that never holds the true action to the end counts as EDT 100 %.
    edts = [r['edt'] if r['recognised_before_end'] else 1.0 for r in runs]
    mean = lambda values: sum(values) / len(values)
    return {
        'runs': len(runs), 'right_first_decision': sum(bool(r['correct']) for r in runs),
        'right_and_held_to_the_end': len(right),
        'mean_edt_all_runs': mean(edts),
        'mean_edt_right_runs': mean([r['edt'] for r in right]) if right else None,
        'objects_found': sum(r['objects_found'] for r in runs), 'objects_true': sum(r['objects_true'] for r in runs),
        'mean_frame_recall': mean([r['mean_frame_recall'] or 0 for r in runs]),
        'mean_frame_precision': mean([r['mean_frame_precision'] or 0 for r in runs]),
        'per_run': [{k: r[k] for k in ('true_action', 'recognised_action', 'edt', 'objects_found', 'objects_true')}
                    for r in runs]}


def summary_lines(summary, path):
    """One line per run and the closing line of scripts/evaluate-system."""
    lines = []
    for r in summary['per_run']:
        edt = '-' if r['edt'] is None else '%.1f %%' % (100 * r['edt'])
        lines.append('  %-8s -> %-8s EDT %-8s objects %d/%d' % (r['true_action'], r['recognised_action'] or 'none',
                                                                edt, r['objects_found'], r['objects_true']))
    runs = summary['runs']
    lines.append('evaluate-system: right first decision %d/%d, right and held to the end %d/%d, mean EDT %.1f %% '
                 '(unrecognised runs count 100 %%), objects found %d/%d; %s'
                 % (summary['right_first_decision'], runs, summary['right_and_held_to_the_end'], runs,
                    100 * summary['mean_edt_all_runs'], summary['objects_found'], summary['objects_true'], path))
    return lines


def main(argv=None):
    """python3 -m kitchen_bringup.run_summary OUT.json RUN.json...: the summary of scripts/demo runs."""
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) < 2:
        print('run_summary: usage: python3 -m kitchen_bringup.run_summary OUT.json RUN.json...', file=sys.stderr)
        return 2
    out, paths = argv[0], argv[1:]
    try:
        runs = []
        for path in paths:
            with open(path) as f:
                runs.append(json.load(f))
        summary = summarise_runs(runs)
        with open(out, 'w') as f:
            json.dump(summary, f, indent=2)
    except (OSError, ValueError, KeyError, TypeError) as error:
        # json.JSONDecodeError is a ValueError; a missing key names the field a run lacks
        print('run_summary: %s: %s' % (type(error).__name__, error), file=sys.stderr)
        return 1
    print('\n'.join(summary_lines(summary, out)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
