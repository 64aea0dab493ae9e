#!/usr/bin/env python3
"""Bad input through the ObjectRecognition nodelet (recognition.launch): each bad cloud or
object array must be dropped, or its objects marked unknown, with the nodelet's /diagnostics
status naming the problem, and the next good frame recognised as usual. A stamp going back
is no error (a looping bag), a repeated one is dropped. An unorganized cloud is no bad input: its
objects must be named as in its organized original, with or without camera_info. Two inputs are only checked for
recovery: a message that cannot be deserialized never reaches the nodelet, and a cloud
without rgb reaches it with pcl_ros's first field layout (it cannot tell)."""
import sys
import threading

import numpy as np
import rospy
import rostest
from check_object_recognition import HEIGHT, WIDTH, synthetic_frame
from kitchen_diagnostics.testing import (XYZ, BadInputCase, InputStatus, cloud, now, truncated, wait_for_subscribers,
                                         wait_until)
from kitchen_msgs.msg import ObjectArray
from sensor_msgs.msg import CameraInfo, PointCloud2

FRAME = 'test_cam_rgb_optical_frame'


def good_frame(stamp):
    """The synthetic frame with its recognisable box only."""
    cloud_msg, objects = synthetic_frame(stamp)
    objects.objects = objects.objects[:1]
    return cloud_msg, objects


def points_of(cloud_msg):
    return np.frombuffer(cloud_msg.data, np.float32).reshape(cloud_msg.height, cloud_msg.width, 4)


class BadInput(BadInputCase):
    GOOD_TIMEOUT_S = 20.0  # the nodelet loads its model first

    @classmethod
    def setUpClass(cls):
        rospy.init_node('recognition_bad_input_test')
        cls.lock = threading.Lock()
        cls.outputs = {}  # stamp -> ObjectArray
        rospy.Subscriber('test_cam/recognised_objects', ObjectArray, cls.on_output)
        cls.status = InputStatus('object_recognition: input')
        cls.cloud_pub = rospy.Publisher('test_cam/sd/points', PointCloud2, queue_size=5)
        cls.objects_pub = rospy.Publisher('test_cam/objects', ObjectArray, queue_size=5)
        assert wait_for_subscribers(cls.cloud_pub, cls.objects_pub)
        cls.info_pub = rospy.Publisher('test_cam/sd/camera_info', CameraInfo, queue_size=1, latch=True)

    @classmethod
    def on_output(cls, msg):
        with cls.lock:
            cls.outputs[msg.header.stamp] = msg

    def output(self, stamp):
        with self.lock:
            return self.outputs.get(stamp)

    def publish(self, cloud_msg, objects):
        self.cloud_pub.publish(cloud_msg)
        self.objects_pub.publish(objects)

    def publish_good(self, stamp):
        self.publish(*good_frame(stamp))

    def processed(self, stamp):
        """The frame came out with its box named."""
        output = self.output(stamp)
        return output is not None and output.objects[0].label not in ('', 'unknown')

    def check_dropped(self, cloud_msg, objects, reason):
        self.publish(cloud_msg, objects)
        self.expect_dropped(reason)

    def test_empty_cloud(self):
        stamp = now()
        self.check_dropped(cloud(np.zeros((0, 0, 4), np.float32), stamp, FRAME), good_frame(stamp)[1],
                           'the cloud is empty')

    def test_all_nan_cloud(self):
        stamp = now()
        self.check_dropped(cloud(np.full((HEIGHT, WIDTH, 4), np.nan, np.float32), stamp, FRAME), good_frame(stamp)[1],
                           'object 0 not recognised')
        self.assertEqual(self.output(stamp).objects[0].label, 'unknown', 'an object of NaN points was named')

    def test_all_nan_unorganized_cloud(self):
        stamp = now()
        self.check_dropped(cloud(np.full((HEIGHT, WIDTH, 4), np.nan, np.float32), stamp, FRAME, organized=False),
                           good_frame(stamp)[1], 'every point is NaN')

    def recognised(self, cloud_msg, objects):
        """The first object of the frame as it came out (None if it did not within 10 s)."""
        self.publish(cloud_msg, objects)
        stamp = cloud_msg.header.stamp
        if not wait_until(lambda: self.output(stamp) is not None, 10.0):
            return None
        return self.output(stamp).objects[0]

    def test_unorganized_cloud_is_recognised_as_its_organized_original(self):
        organized = self.recognised(*good_frame(now()))
        self.assertNotIn(organized.label, ('', 'unknown'))

        def unorganized():
            stamp = now()
            cloud_msg, objects = good_frame(stamp)
            return self.recognised(cloud(points_of(cloud_msg), stamp, FRAME, organized=False), objects)

        fitted = unorganized()  # on a grid of intrinsics fitted to the points
        self.assertIsNotNone(fitted, 'the unorganized frame did not come out')
        self.assertEqual((fitted.label, fitted.shape), (organized.label, organized.shape))
        # The synthetic frame's camera: x = (col - 32) * 4 mm at 1.2 m, y = (row - 25) * 4 mm.
        info = CameraInfo(width=WIDTH, height=HEIGHT, K=[300.0, 0, 32.0, 0, 300.0, 25.0, 0, 0, 1])
        info.header.frame_id = FRAME
        self.info_pub.publish(info)
        self.assertTrue(wait_until(lambda: self.info_pub.get_num_connections() > 0, 10.0), 'nobody takes camera_info')
        from_info = unorganized()  # on the camera's own grid: the organized frame's pixels
        self.assertIsNotNone(from_info, 'the unorganized frame did not come out')
        # (Confidences are smoothed over the frames: only what is named is compared.)
        self.assertEqual((from_info.label, from_info.shape), (organized.label, organized.shape))

    def test_indices_outside_the_cloud(self):
        stamp = now()
        cloud_msg, objects = synthetic_frame(stamp)
        self.check_dropped(cloud_msg, objects, 'object 1 not recognised: object recognition: index %d outside the'
                           % (WIDTH * HEIGHT + 7))
        self.assertNotIn(self.output(stamp).objects[0].label, ('', 'unknown'), 'the good object was not named')

    def test_frame_without_a_transform(self):
        stamp = now()
        cloud_msg, objects = good_frame(stamp)
        cloud_msg.header.frame_id = objects.header.frame_id = 'nowhere_frame'
        self.check_dropped(cloud_msg, objects, "no transform for the cloud frame 'nowhere_frame'")

    def test_duplicated_stamp(self):
        self.check_dropped(*good_frame(self.last_good), 'repeats the last frame')

    def test_stamp_going_backwards(self):
        stamp = self.last_good - rospy.Duration(5.0)
        self.publish(*good_frame(stamp))
        self.assertTrue(wait_until(lambda: self.output(stamp) is not None, 5.0), 'a frame 5 s back was not recognised')
        self.assert_recovers('stamps that went back')

    def test_cloud_without_rgb(self):
        stamp = now()
        cloud_msg, objects = good_frame(stamp)
        self.publish(cloud(points_of(cloud_msg), stamp, FRAME, fields=XYZ), objects)
        self.assert_recovers('a cloud without rgb')

    def test_message_that_cannot_be_deserialized(self):
        stamp = now()
        cloud_msg, objects = good_frame(stamp)
        self.publish(truncated(cloud_msg), objects)
        self.assert_recovers('a corrupt cloud')


if __name__ == '__main__':
    rostest.rosrun('kitchen_recognition', 'bad_input', BadInput, sys.argv)
