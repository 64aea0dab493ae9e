"""centre_error_by_visibility --run EVALUATION.json --scenes DIR [--json OUT]: the mean centre error
of an evaluate_segmentation run, per band of the objects' unoccluded fraction.

evaluate_segmentation's JSON gives each labelled object's box-centre offset (scenes[].objects[]:
id, best_iou, centre_offset_m when matched); the sidecars of make_segmentation_dataset
(DIR/NAME.json) give each object's visibility in its view. Together they show how much of the
centre error partly hidden objects make."""
import argparse
import json
import math
import os
import sys

BANDS = ((0.0, 0.5), (0.5, 0.8), (0.8, 0.95), (0.95, 1.0))


def band_of(visibility):
    """Index into BANDS, the last one closed at 1."""
    for k, (low, high) in enumerate(BANDS):
        if low <= visibility < high or (k == len(BANDS) - 1 and visibility == high):
            return k
    raise ValueError('visibility %r is outside 0..1' % visibility)


def load_json(path, what):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as error:
        raise ValueError('%s %s: %s' % (what, path, error)) from None


def centre_errors_by_visibility(run, scenes_dir):
    """[{'visibility': [low, high], 'objects': n, 'mean_centre_error_m': e or None}] per band, over
    the matched objects of the run whose sidecar gives a visibility."""
    errors = [[] for _ in BANDS]
    for scene in run.get('scenes', []):
        side = load_json(os.path.join(scenes_dir, scene['name'] + '.json'), 'sidecar')
        visibility = {o['id']: o['visibility'] for o in side.get('objects', []) if 'visibility' in o}
        for match in scene.get('objects', []):
            offset = match.get('centre_offset_m')
            if offset is not None and match['id'] in visibility:
                errors[band_of(visibility[match['id']])].append(math.sqrt(sum(v * v for v in offset)))
    return [{'visibility': list(band), 'objects': len(e), 'mean_centre_error_m': sum(e) / len(e) if e else None}
            for band, e in zip(BANDS, errors)]


def main(argv=None):
    parser = argparse.ArgumentParser(prog='centre_error_by_visibility', description=__doc__.split('\n\n')[0])
    parser.add_argument('--run', required=True, help="evaluate_segmentation's --json output")
    parser.add_argument('--scenes', required=True, help='the folder it evaluated (with the sidecars)')
    parser.add_argument('--json', help='write the bands here too')
    args = parser.parse_args(argv)
    try:
        bands = centre_errors_by_visibility(load_json(args.run, 'evaluation'), args.scenes)
    except (ValueError, KeyError, TypeError) as error:
        parser.exit(2, 'centre_error_by_visibility: %s\n' % error)
    print('visible    objects  mean centre error')
    for b in bands:
        error = '%.1f mm' % (1000 * b['mean_centre_error_m']) if b['objects'] else '-'
        print('%.2f-%.2f  %7d  %s' % (b['visibility'][0], b['visibility'][1], b['objects'], error))
    if args.json:
        with open(args.json, 'w') as f:
            json.dump({'run': args.run, 'scenes': args.scenes, 'bands': bands}, f, indent=1)
    return 0


if __name__ == '__main__':
    sys.exit(main())
