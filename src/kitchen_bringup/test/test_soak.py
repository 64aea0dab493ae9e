"""The figures of a soak run."""
import os
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'src'))
from kitchen_bringup.soak import TopicCounter, frame_accounting, memory_trend, rate_and_latency, rss_kib  # noqa: E402


def test_memory_of_this_process_is_read_and_a_missing_process_is_none():
    assert rss_kib(os.getpid()) > 1000
    assert rss_kib(2 ** 22 + 12345) is None


def test_memory_growth_compares_medians_of_the_first_and_last_thirds():
    swinging = [1000, 1070, 1000, 1000, 1070, 1000]  # a frame in flight now and then: no growth
    growing = [1000, 1000, 1020, 1030, 1100, 1100]
    samples = [{'minute': i, 'kib': {'/a': a, '/b': b}} for i, (a, b) in enumerate(zip(swinging, growing))]
    trend = memory_trend(samples)
    assert trend['/a']['growth_percent'] == pytest.approx(0.0)
    assert trend['/b']['growth_percent'] == pytest.approx(10.0)
    assert trend['/a']['floor_growth_percent'] == pytest.approx(0.0)
    assert trend['/b']['floor_growth_percent'] == pytest.approx(10.0)
    plateau = memory_trend([{'minute': m, 'kib': {'/m': kib}} for m, kib in enumerate(
        [1000, 1070, 1000, 1000, 1070, 1000, 1000, 1140, 1140]  # the allocator keeps a peak at the end
    )])
    assert plateau['/m']['growth_percent'] > 5.0 and plateau['/m']['floor_growth_percent'] == pytest.approx(0.0)
    gone = memory_trend([{'minute': 0, 'kib': {'/c': 500}}, {'minute': 1, 'kib': {}}, {'minute': 2, 'kib': {}}])
    assert gone['/c']['last_kib'] is None and gone['/c']['growth_percent'] is None


def test_longest_silence_includes_the_ends_of_the_span():
    counter = TopicCounter([11.0, 12.0, 17.0])
    result = counter.result(10.0, 20.0)
    assert result['messages'] == 3 and result['rate_hz'] == pytest.approx(0.3)
    assert result['longest_silence_s'] == pytest.approx(5.0)
    assert TopicCounter().result(0.0, 4.0)['longest_silence_s'] == pytest.approx(4.0)


def test_every_input_frame_is_processed_or_counted_as_dropped_at_each_stage():
    f = frame_accounting(inputs=100, stages={'calibration': (96, 1), 'object_recognition': (90, 4)})
    assert f['input_frames'] == 100
    assert f['stages']['calibration']['not_taken_in'] == 3
    assert f['stages']['object_recognition'] == {'processed': 90, 'dropped_bad_input': 4, 'not_taken_in': 6}
    for stage in f['stages'].values():
        assert stage['processed'] + stage['dropped_bad_input'] + stage['not_taken_in'] == f['input_frames']


def test_rate_and_latency_of_a_topic():
    r = rate_and_latency([0.05] * 19 + [0.25], 4.0)
    assert r['messages'] == 20 and r['rate_hz'] == pytest.approx(5.0)
    assert r['latency_mean_ms'] == pytest.approx(60.0) and r['latency_p95_ms'] == pytest.approx(60.0)
    assert rate_and_latency([], 4.0)['latency_mean_ms'] is None
