"""The figures of a soak run."""
import os
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'src'))
from kitchen_bringup.soak import TopicCounter, frame_accounting, memory_growth, rss_kib  # noqa: E402


def test_memory_of_this_process_is_read_and_a_missing_process_is_none():
    assert rss_kib(os.getpid()) > 1000
    assert rss_kib(2 ** 22 + 12345) is None


def test_memory_growth_in_percent_of_the_warm_value():
    growth = memory_growth({'/a': 1000, '/b': 2000}, {'/a': 1050})
    assert growth['/a']['growth_percent'] == pytest.approx(5.0)
    assert growth['/b'] == {'warm_kib': 2000, 'end_kib': None, 'growth_percent': None}


def test_longest_silence_includes_the_ends_of_the_span():
    counter = TopicCounter([11.0, 12.0, 17.0])
    result = counter.result(10.0, 20.0)
    assert result['messages'] == 3 and result['rate_hz'] == pytest.approx(0.3)
    assert result['longest_silence_s'] == pytest.approx(5.0)
    assert TopicCounter().result(0.0, 4.0)['longest_silence_s'] == pytest.approx(4.0)


def test_every_input_frame_is_processed_or_counted_as_dropped():
    f = frame_accounting(inputs=100, processed=90, dropped_bad=4)
    assert f['not_taken_in'] == 6
    assert f['processed'] + f['dropped_bad_input'] + f['not_taken_in'] == f['input_frames']
