"""kitchen_bringup.multihost: the figures of a run over several hosts, from made-up records."""
import pytest

from kitchen_bringup import multihost


def objects(wall, stamp, cameras=('cam1', 'cam2', 'cam3')):
    return {'topic': '/kitchen/objects', 'wall': wall, 'stamp': stamp, 'cameras': list(cameras)}


def test_send_rates_are_bytes_over_the_time_between_the_first_and_last_sample_inside():
    samples = [(0.0, {'cam1': 0, 'core': 0}), (10.0, {'cam1': 1000, 'core': 50}), (20.0, {'cam1': 3000, 'core': 100}),
               (30.0, {'cam1': 9000, 'core': 900})]
    assert multihost.send_rates(samples, 5.0, 25.0) == {'cam1': 200.0, 'core': 5.0}
    assert multihost.send_rates(samples, 5.0, 15.0) == {}


def test_longest_pause_counts_the_gap_that_spans_the_fault_start():
    assert multihost.longest_pause([0.0, 1.0, 2.0, 5.5, 6.0], 2.5, 6.0) == pytest.approx(3.5)
    assert multihost.longest_pause([0.0, 1.0, 2.0], 1.5, 9.0) == pytest.approx(7.0)   # never came back
    assert multihost.longest_pause([3.0], 1.0, 4.0) is None


def test_longest_stamp_gap_uses_scene_time_of_the_messages_around_the_fault():
    messages = [objects(0.0, 100.0), objects(1.0, 100.5), objects(4.0, 101.25), objects(5.0, 101.5)]
    assert multihost.longest_stamp_gap(messages, 1.5, 5.0) == pytest.approx(0.75)


def test_latency_runs_from_the_clock_reaching_the_stamp_to_the_fused_objects():
    records = [{'clock': 100.0, 'wall': 10.0}, {'clock': 100.5, 'wall': 10.6}, {'clock': 100.5, 'wall': 11.0},
               objects(10.4, 100.0), objects(11.5, 100.5), objects(12.0, 99.0)]
    assert multihost.object_latencies(records) == pytest.approx([0.4, 0.9])


def test_dispatcher_events_find_the_camera_left_out_then_fused_again():
    records = [{'topic': '/rosout', 'wall': 1.0, 'msg': 'no objects from cam3 for 0.5 s: fusing cam1 cam2'},
               {'topic': '/rosout', 'wall': 5.0, 'msg': 'no objects from cam2 for 0.5 s: fusing cam1 cam3'},
               {'topic': '/rosout', 'wall': 9.0, 'msg': 'objects from cam2 again: fusing cam1 cam2 cam3'}]
    assert multihost.dispatcher_events(records, 'cam2', 2.0) == (5.0, 9.0)
    assert multihost.dispatcher_events(records, 'cam1', 0.0) == (None, None)


def test_fault_figures_of_a_camera_cut():
    records = [objects(t * 0.5, 100 + t * 0.25) for t in range(60)]
    records += [{'topic': '/rosout', 'wall': 6.0, 'msg': 'no objects from cam2 for 0.5 s: fusing cam1 cam3'},
                {'topic': '/rosout', 'wall': 16.5, 'msg': 'objects from cam2 again: fusing cam1 cam2 cam3'},
                {'topic': '/kitchen/action', 'wall': 8.0, 'stamp': 1.0, 'recognised': 'coffee'},
                {'topic': '/kitchen/action', 'wall': 9.0, 'stamp': 1.0, 'recognised': ''},
                {'crossing': {'/cam2/objects': ['cam2>core']}, 'wall': 14.0},
                {'crossing': {'/cam1/objects': ['cam1>core'], '/cam2/objects': ['cam2>core']}, 'wall': 20.0}]
    figures = multihost.fault_figures(records, {'name': 'link', 'camera': 'cam2', 'start': 5.2, 'end': 15.2})
    assert figures['objects_pause_s'] == pytest.approx(0.5)
    assert figures['objects_pause_scene_s'] == pytest.approx(0.25)
    assert figures['camera_left_out_after_s'] == pytest.approx(0.8)
    assert figures['camera_fused_again_after_restore_s'] == pytest.approx(1.3)
    assert (figures['actions_during'], figures['recognised_during']) == (2, 1)
    assert figures['crossing_topics_after_restore'] == ['/cam1/objects', '/cam2/objects']


def test_crossing_topics_pair_publisher_and_subscriber_hosts():
    state = [[['/cam1/objects', ['/cam1_object_recognition']], ['/cam1/sd/points', ['/cam1_sim']]],
             [['/cam1/objects', ['/dispatcher']], ['/cam1/sd/points', ['/cam1_manager']]], []]
    uris = {'/cam1_object_recognition': 'http://cam1:4000/', '/cam1_sim': 'http://cam1:4001/',
            '/dispatcher': 'http://core:4002/', '/cam1_manager': 'http://cam1:4003/'}
    assert multihost.crossing_topics(state, uris) == {'/cam1/objects': ['cam1>core']}


def test_summary_lines_name_every_host_and_fault():
    records = [{'clock': 100.0, 'wall': 10.0}, objects(10.3, 100.0), {'topic': '/cam1/objects', 'wall': 10.2, 'stamp': 100.0},
               {'crossing': {'/clock': ['core>cam1']}, 'wall': 10.0}, {'crossing': {'/tf': ['core>cam1']}, 'wall': 11.0}]
    samples = [(10.0, {'master': 0, 'cam1': 0}), (12.0, {'master': 200, 'cam1': 4000})]
    network = multihost.network_summary(records, samples, ['master', 'cam1'], ['cam1'], 9.0, 13.0)
    assert network['send_bytes_per_s'] == {'master': 100.0, 'cam1': 2000.0}
    assert network['cameras_send_bytes_per_s'] == 2000.0
    assert network['camera_objects_heard_on_core'] == {'cam1': 1}
    assert network['cameras_in_fused_objects'] == ['cam1', 'cam2', 'cam3']
    assert network['crossing_topics'] == {'/clock': ['core>cam1'], '/tf': ['core>cam1']}
    lines = multihost.summary_lines(network)
    assert 'master 100' in lines[0] and 'cam1 2000' in lines[0]
    assert 'mean 300 ms' in lines[3]
