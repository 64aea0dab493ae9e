"""The figures of a run over several hosts (scripts/multihost), without ROS: the bytes each host
sends, the latency and the pauses of /kitchen/objects around each fault, the dispatcher leaving a
camera out and taking it back, and the topics whose messages cross from one host to another.

Input: the JSON lines written by multihost_monitor on the core host (one record per message, wall
clock in "wall") and the interface counters scripts/multihost samples in every namespace.
"""
import json
import urllib.parse

from kitchen_bringup.soak import rate_and_latency

DISPATCHER_DROP, DISPATCHER_BACK = 'no objects from', 'objects from'
RECOVERY_S = 10.0   # a fault's pause is looked for from the cut until this long after the restore


def read_records(path):
    """The monitor's JSON lines; a line cut short by the end of the run is skipped."""
    records = []
    with open(path) as lines:
        for line in lines:
            try:
                records.append(json.loads(line))
            except json.JSONDecodeError:
                continue
    return records


def read_counters(path):
    """Lines 'wall host tx_bytes' -> [(wall, {host: tx_bytes})], one entry per sampling time."""
    samples = {}
    with open(path) as lines:
        for line in lines:
            words = line.split()
            if len(words) == 3:
                samples.setdefault(float(words[0]), {})[words[1]] = int(words[2])
    return sorted(samples.items())


def send_rates(samples, start, end):
    """{host: bytes/s} sent between the first and the last sample inside [start, end]."""
    inside = [sample for sample in samples if start <= sample[0] <= end]
    if len(inside) < 2 or inside[-1][0] <= inside[0][0]:
        return {}
    (t0, first), (t1, last) = inside[0], inside[-1]
    return {host: (last[host] - first[host]) / (t1 - t0) for host in sorted(last) if host in first}


def topic_records(records, topic):
    return [r for r in records if r.get('topic') == topic]


def longest_pause(times, start, end):
    """Longest gap between two consecutive times that overlaps [start, end] (a stream that does
    not come back before end counts up to end); None without a time before start."""
    times = sorted(times)
    before = [t for t in times if t <= start]
    if not before:
        return None
    inside = [before[-1]] + [t for t in times if start < t <= end]
    if inside[-1] < end and not any(t > end for t in times):
        inside.append(end)
    return max(b - a for a, b in zip(inside, inside[1:])) if len(inside) > 1 else end - start


def longest_stamp_gap(messages, start, end):
    """Longest step between the stamps (scene time) of consecutive messages, among those that
    arrived in [start, end] and the last one before; None without one before start."""
    messages = sorted(messages, key=lambda r: r['wall'])
    before = [r for r in messages if r['wall'] <= start]
    if not before:
        return None
    stamps = [before[-1]['stamp']] + [r['stamp'] for r in messages if start < r['wall'] <= end]
    return max((b - a for a, b in zip(stamps, stamps[1:])), default=None)


def object_latencies(records):
    """Seconds from the wall time the clock reached a frame's stamp on the core host (the frame's
    capture) to the arrival of /kitchen/objects with that stamp."""
    captured = {}
    for record in records:
        if 'clock' in record:
            captured.setdefault(round(record['clock'], 6), record['wall'])
    return [r['wall'] - captured[round(r['stamp'], 6)] for r in topic_records(records, '/kitchen/objects')
            if round(r['stamp'], 6) in captured]


def dispatcher_events(records, camera, start):
    """(wall time the dispatcher left camera out, wall time it fused it again), each None when it
    did not, from the dispatcher's log lines after start."""
    left = back = None
    for record in topic_records(records, '/rosout'):
        words = record['msg'].split(':')[0].split()
        if record['wall'] < start or camera not in words:
            continue
        if left is None and record['msg'].startswith(DISPATCHER_DROP):
            left = record['wall']
        elif left is not None and back is None and record['msg'].startswith(DISPATCHER_BACK):
            back = record['wall']
    return left, back


def recognised_during(records, start, end):
    """(action messages between start and end, how many of them recognise an action)."""
    actions = [r for r in topic_records(records, '/kitchen/action') if start <= r['wall'] <= end]
    return len(actions), sum(1 for r in actions if r['recognised'])


def fault_figures(records, fault):
    """The figures of one fault {'name', 'camera', 'start', 'end'} (wall times of the cut and of the
    restore; end is when the host is back): pause of /kitchen/objects, dispatcher, A2SN."""
    objects = topic_records(records, '/kitchen/objects')
    after = [r['wall'] for r in objects if r['wall'] > fault['end']]
    until = fault['end'] + RECOVERY_S
    figures = {'fault': fault['name'], 'host': fault['camera'] or 'master',
               'objects_pause_s': longest_pause([r['wall'] for r in objects], fault['start'], until),
               'objects_pause_scene_s': longest_stamp_gap(objects, fault['start'], until),
               'objects_again_after_restore_s': after[0] - fault['end'] if after else None}
    if fault['camera']:
        left, back = dispatcher_events(records, fault['camera'], fault['start'])
        figures['camera_left_out_after_s'] = None if left is None else left - fault['start']
        figures['camera_fused_again_after_restore_s'] = None if back is None else back - fault['end']
    figures['actions_during'], figures['recognised_during'] = recognised_during(records, fault['start'], until)
    # the master's graph after the restore: a restarted master knows the other hosts' topics again
    graphs = [r['crossing'] for r in records if 'crossing' in r and r['wall'] > fault['end']]
    figures['crossing_topics_after_restore'] = sorted(graphs[0]) if graphs else None
    return figures


def cameras_heard(records, cameras):
    """{camera: /camN/objects messages the core host received}."""
    return {camera: len(topic_records(records, '/%s/objects' % camera)) for camera in cameras}


def host_of(uri):
    return urllib.parse.urlparse(uri).hostname


def crossing_topics(system_state, node_uris):
    """Topics with a publisher and a subscriber on different hosts: {topic: ['pub_host>sub_host']}.
    system_state: the master's getSystemState; node_uris: {node: XML-RPC URI}."""
    publishers, subscribers = dict(system_state[0]), dict(system_state[1])
    crossing = {}
    for topic, nodes in publishers.items():
        pairs = {'%s>%s' % (host_of(node_uris[p]), host_of(node_uris[s]))
                 for p in nodes for s in subscribers.get(topic, []) if p in node_uris and s in node_uris
                 and host_of(node_uris[p]) != host_of(node_uris[s])}
        if pairs:
            crossing[topic] = sorted(pairs)
    return crossing


def network_summary(records, samples, hosts, cameras, start, end, faults=()):
    """The multihost part of the run's JSON."""
    latencies = object_latencies(records)
    crossing = {}   # over the whole run: a topic crosses while both ends run
    for record in records:
        for topic, pairs in record.get('crossing', {}).items():
            crossing[topic] = sorted(set(crossing.get(topic, [])) | set(pairs))
    rates = send_rates(samples, start, end)
    return {'send_bytes_per_s': {host: rates.get(host) for host in hosts},
            'cameras_send_bytes_per_s': sum(rates.get(c, 0.0) for c in cameras) if rates else None,
            'total_send_bytes_per_s': sum(rates.values()) if rates else None,
            'camera_objects_heard_on_core': cameras_heard(records, cameras),
            'cameras_in_fused_objects': sorted({c for r in topic_records(records, '/kitchen/objects')
                                                for c in r['cameras']}),
            'objects_latency': rate_and_latency(latencies, max(end - start, 1e-9)),
            'crossing_topics': crossing,
            'faults': [fault_figures(records, fault) for fault in faults]}


def _ms(value):
    return '-' if value is None else '%.0f' % value


def _s(value):
    return '-' if value is None else '%.1f' % value


def summary_lines(network):
    """What scripts/multihost prints after the demo's summary."""
    rates = network['send_bytes_per_s']
    lines = ['network: bytes/s sent ' + ', '.join('%s %s' % (host, '-' if r is None else '%.0f' % r)
                                                 for host, r in rates.items()),
             'network: cameras %s bytes/s, all hosts %s bytes/s (one 512x424 XYZRGB cloud stream at 2 Hz: %d)' % (
                 _s(network['cameras_send_bytes_per_s']), _s(network['total_send_bytes_per_s']), 512 * 424 * 32 * 2),
             'network: objects heard on core ' + ', '.join('%s %d' % item for item in
                                                         network['camera_objects_heard_on_core'].items())]
    latency = network['objects_latency']
    lines.append('latency: /kitchen/objects from the camera stamp mean %s ms, p95 %s ms (%d frames)' % (
        _ms(latency['latency_mean_ms']), _ms(latency['latency_p95_ms']), latency['messages']))
    lines.append('crossing: ' + (', '.join(sorted(network['crossing_topics'])) or 'none seen'))
    for fault in network['faults']:
        line = 'fault %s (%s): /kitchen/objects longest pause %s s (%s s of scene time), again %s s after the restore' % (
            fault['fault'], fault['host'], _s(fault['objects_pause_s']), _s(fault['objects_pause_scene_s']),
            _s(fault['objects_again_after_restore_s']))
        if 'camera_left_out_after_s' in fault:
            line += ', left out %s s after the cut, fused again %s s after the restore' % (
                _s(fault['camera_left_out_after_s']), _s(fault['camera_fused_again_after_restore_s']))
        after = fault['crossing_topics_after_restore']
        lines.append(line + ', action recognised in %d of %d messages meanwhile; topics across hosts after it: %s' % (
            fault['recognised_during'], fault['actions_during'], '-' if after is None else len(after)))
    return lines


def main(argv=None):
    """python3 -m kitchen_bringup.multihost RUN_DIR JSON [--one-host]: adds the network figures of
    a run's records to its JSON summary and prints them (scripts/multihost calls it at the end)."""
    import argparse
    import os
    import sys
    parser = argparse.ArgumentParser(prog='kitchen_bringup.multihost', description=main.__doc__.split(':')[0])
    parser.add_argument('run_dir')
    parser.add_argument('json')
    parser.add_argument('--hosts', default='master core cam1 cam2 cam3')
    parser.add_argument('--cameras', default='cam1 cam2 cam3')
    parser.add_argument('--one-host', action='store_true', help='one namespace: no link to count')
    args = parser.parse_args(argv)
    records = read_records(os.path.join(args.run_dir, 'records.jsonl'))
    clock = [r['wall'] for r in records if 'clock' in r]
    arrivals = [r['wall'] for r in topic_records(records, '/kitchen/objects')]
    if not clock or not arrivals:
        print('multihost: no fused objects reached the core host (logs: %s)' % args.run_dir, file=sys.stderr)
        return 1
    faults_path = os.path.join(args.run_dir, 'faults.jsonl')
    faults = read_records(faults_path) if os.path.exists(faults_path) else []
    samples = [] if args.one_host else read_counters(os.path.join(args.run_dir, 'counters.txt'))
    network = network_summary(records, samples, args.hosts.split(), args.cameras.split(), clock[0], arrivals[-1],
                              faults)
    result = {}
    if os.path.exists(args.json):
        with open(args.json) as existing:
            result = json.load(existing)
    result['network'] = network
    with open(args.json, 'w') as out:
        json.dump(result, out, indent=2)
    print('\n'.join(summary_lines(network)))
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
