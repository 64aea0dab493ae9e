#!/usr/bin/env python3
"""Bad compressed images through a camera's depth decoder (decode_camera.launch): each bad
payload must be dropped with the decoder's /diagnostics status naming the problem, and the
next good image decoded as usual. Stamps that go back or repeat are no error for a decoder
that keeps no state; a message that cannot be deserialized never reaches the nodelet
(roscpp drops it), so only recovery is checked for it."""
import sys
import threading

import cv2
import numpy as np
import rospy
import rostest
from kitchen_diagnostics.testing import BadInputCase, InputStatus, now, truncated, wait_for_subscribers
from sensor_msgs.msg import CompressedImage, Image

WIDTH, HEIGHT = 512, 424
DEPTH_FORMAT = '16UC1; png compressed'


def encoded(image, extension):
    ok, data = cv2.imencode(extension, image)
    assert ok
    return data.tobytes()


def compressed(data, stamp, fmt=DEPTH_FORMAT):
    msg = CompressedImage(format=fmt, data=data)
    msg.header.stamp, msg.header.frame_id = stamp, 'cam1_rgb_optical_frame'
    return msg


class BadInput(BadInputCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('decode_bad_input_test')
        cls.lock = threading.Lock()
        cls.stamps = set()
        rospy.Subscriber('cam1/sd/image_depth', Image, cls.on_image)
        cls.status = InputStatus('decode_depth: input')
        cls.pub = rospy.Publisher('cam1/sd/image_depth/compressed', CompressedImage, queue_size=5)
        assert wait_for_subscribers(cls.pub)
        cls.depth_png = encoded(np.full((HEIGHT, WIDTH), 1500, np.uint16), '.png')

    @classmethod
    def on_image(cls, msg):
        with cls.lock:
            cls.stamps.add(msg.header.stamp)

    def processed(self, stamp):
        with self.lock:
            return stamp in self.stamps

    def publish_good(self, stamp):
        self.pub.publish(compressed(self.depth_png, stamp))

    def check_dropped(self, bad, reason):
        self.pub.publish(bad)
        self.expect_dropped(reason)
        self.assertFalse(self.processed(bad.header.stamp), 'the bad image was published')

    def test_empty_data(self):
        self.check_dropped(compressed(b'', now()), 'compressed image has no data')

    def test_garbage_data(self):
        self.check_dropped(compressed(bytes(range(256)) * 40, now()), 'cannot be decoded')

    def test_png_cut_in_half(self):
        self.check_dropped(compressed(self.depth_png[:len(self.depth_png) // 2], now()), 'cannot be decoded')

    def test_format_contradicting_the_payload(self):
        colour = encoded(np.zeros((HEIGHT, WIDTH, 3), np.uint8), '.jpg')
        self.check_dropped(compressed(colour, now()), "format names encoding '16UC1'")

    def test_ten_times_oversized_image(self):
        huge = encoded(np.zeros((HEIGHT * 10, WIDTH * 10), np.uint16), '.png')
        self.check_dropped(compressed(huge, now()), 'decoded image 5120x4240 is larger than the limit')

    def test_stamp_going_backwards(self):
        self.pub.publish(compressed(self.depth_png, self.last_good - rospy.Duration(5.0)))
        self.assert_recovers('stamps that went back')

    def test_duplicated_stamp(self):
        self.pub.publish(compressed(self.depth_png, self.last_good))
        self.assert_recovers('a repeated stamp')

    def test_message_that_cannot_be_deserialized(self):
        self.pub.publish(truncated(compressed(self.depth_png, now())))
        self.assert_recovers('a corrupt message')


if __name__ == '__main__':
    rostest.rosrun('kitchen_rgbd', 'bad_input', BadInput, sys.argv)
