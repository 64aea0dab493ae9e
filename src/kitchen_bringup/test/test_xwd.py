"""The XWD reader behind the rviz screenshots."""
import os
import struct
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'src'))
from kitchen_bringup.xwd import XwdError, read_xwd  # noqa: E402


def xwd_bytes(rgb, byte_order=0, bits_per_pixel=32, pad_pixels=2):
    """A 32-bit TrueColor ZPixmap dump as Xvfb writes it, rows padded."""
    height, width, _ = rgb.shape
    name = b'Xvfb\0'
    header_size = 100 + len(name)
    bytes_per_line = 4 * (width + pad_pixels)
    fields = [header_size, 7, 2, 24, width, height, 0, byte_order, 32, byte_order, 32, bits_per_pixel,
              bytes_per_line, 4, 0xff0000, 0xff00, 0xff, 8, 256, 1, width, height, 0, 0, 0]
    pixels = np.zeros((height, width + pad_pixels), np.uint32)
    pixels[:, :width] = (rgb[..., 0].astype(np.uint32) << 16) | (rgb[..., 1].astype(np.uint32) << 8) | rgb[..., 2]
    body = pixels.astype('<u4' if byte_order == 0 else '>u4').tobytes()
    return struct.pack('>25I', *fields) + name + bytes(12) + body


@pytest.mark.parametrize('byte_order', [0, 1])
def test_pixels_come_back_in_rgb_order(byte_order):
    rgb = np.random.default_rng(0).integers(0, 256, (5, 7, 3), dtype=np.uint8)
    assert np.array_equal(read_xwd(xwd_bytes(rgb, byte_order)), rgb)


def test_truncated_or_foreign_dumps_are_refused():
    rgb = np.zeros((4, 4, 3), np.uint8)
    with pytest.raises(XwdError, match='truncated'):
        read_xwd(xwd_bytes(rgb)[:-10])
    with pytest.raises(XwdError, match='32-bit'):
        read_xwd(xwd_bytes(rgb, bits_per_pixel=16))
    with pytest.raises(XwdError, match='not an XWD'):
        read_xwd(b'abc')
