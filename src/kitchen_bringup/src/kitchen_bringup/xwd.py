"""Reads the X window dump that Xvfb keeps of its screen (``Xvfb -fbdir DIR``) as an RGB
array, so that a screenshot of rviz needs no X client tool (ROS-free)."""
import numpy as np

HEADER_FIELDS = 25  # CARD32 fields of XWDFileHeader
XWD_COLOR_BYTES = 12
Z_PIXMAP = 2
LSB_FIRST = 0


class XwdError(ValueError):
    pass


def read_xwd(data):
    """XWD bytes (32 bits per pixel TrueColor, Xvfb's format) -> uint8 array (height, width, 3)."""
    if len(data) < 4 * HEADER_FIELDS:
        raise XwdError('not an XWD image: %d bytes' % len(data))
    fields = np.frombuffer(data, '>u4', HEADER_FIELDS)
    header_size, pixmap_format, width, height = int(fields[0]), int(fields[2]), int(fields[4]), int(fields[5])
    byte_order, bits_per_pixel, bytes_per_line = int(fields[7]), int(fields[11]), int(fields[12])
    masks, ncolors = fields[14:17], int(fields[19])
    if pixmap_format != Z_PIXMAP or bits_per_pixel != 32:
        raise XwdError('only 32-bit ZPixmap XWD images are read (format %d, %d bits per pixel)'
                       % (pixmap_format, bits_per_pixel))
    start = header_size + ncolors * XWD_COLOR_BYTES
    if len(data) < start + bytes_per_line * height:
        raise XwdError('XWD image truncated: %d bytes for %dx%d' % (len(data), width, height))
    rows = np.frombuffer(data, '<u4' if byte_order == LSB_FIRST else '>u4', height * bytes_per_line // 4, start)
    pixels = rows.reshape(height, bytes_per_line // 4)[:, :width]
    channels = [(pixels & int(mask)) >> _shift(int(mask)) for mask in masks]
    return np.stack(channels, axis=-1).astype(np.uint8)


def _shift(mask):
    return (mask & -mask).bit_length() - 1
