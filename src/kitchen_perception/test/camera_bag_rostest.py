#!/usr/bin/env python3
"""Object boxes and calibration of one camera pipeline against the simulator's ground truth.

Collects the ObjectArray of the camera and the ground truth of the same
stamps once the Registrar has finished its ICP frames, matches each visible
ground-truth object to the nearest detected box centre (within 6 cm), and
checks recall, precision and the mean centre error. Unmatched boxes (false
positives) and the error per object are printed, so a failure says what went
wrong. A second test compares the refined camera pose on tf with the
simulator's true one.
"""
import collections
import math
import statistics
import sys
import time
import unittest

import numpy

import rospy
import rostest
import tf2_ros
from kitchen_msgs.msg import ObjectArray

MATCH_DISTANCE = 0.06  # m
SKIP_FRAMES = 4        # the ICP frames (3) and one more
FRAMES = 10
MAX_CALIBRATION_ERROR = (0.005, 0.5)  # m, degrees
BAG_RATE_HZ = 2.0


def centre(obj):
    p = obj.pose.position
    return (p.x, p.y, p.z)


def matrix(transform):
    """4x4 homogeneous matrix of a geometry_msgs/Transform."""
    q, t = transform.rotation, transform.translation
    x, y, z, w = q.x, q.y, q.z, q.w
    m = numpy.identity(4)
    m[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    m[:3, 3] = (t.x, t.y, t.z)
    return m


class ObjectsMatchGroundTruth(unittest.TestCase):
    def setUp(self):
        self.camera = rospy.get_param('~camera', 'cam2')
        self.detections = []
        self.truth = {}
        self.arrivals = []  # wall-clock time of each ObjectArray
        rospy.Subscriber('/%s/object_segmentation/objects' % self.camera, ObjectArray,
                         lambda msg: (self.detections.append(msg), self.arrivals.append(time.time())))
        rospy.Subscriber('/kitchen_sim/ground_truth/objects', ObjectArray,
                         lambda msg: self.truth.__setitem__(msg.header.stamp, msg))

    def wait_for_frames(self):
        deadline = time.time() + 90.0  # wall clock: the bag's time loops
        while len(self.detections) < SKIP_FRAMES + FRAMES and time.time() < deadline and not rospy.is_shutdown():
            time.sleep(0.1)
        self.assertGreaterEqual(len(self.detections), SKIP_FRAMES + FRAMES, 'too few ObjectArray messages')
        return self.detections[SKIP_FRAMES:SKIP_FRAMES + FRAMES]

    def test_boxes_match_ground_truth(self):
        visible = detected = matched = 0
        errors = []
        per_object = collections.defaultdict(list)
        for frame in self.wait_for_frames():
            truth = self.truth.get(frame.header.stamp)
            self.assertIsNotNone(truth, 'no ground truth at %s' % frame.header.stamp)
            free = list(frame.objects)
            detected += len(free)
            for obj in truth.objects:
                if self.camera not in obj.cameras:
                    continue
                visible += 1
                if not free:
                    print('%s: missed %s' % (self.camera, obj.label), file=sys.stderr)
                    continue
                best = min(free, key=lambda d: math.dist(centre(d)[:2], centre(obj)[:2]))
                if math.dist(centre(best)[:2], centre(obj)[:2]) <= MATCH_DISTANCE:
                    free.remove(best)
                    matched += 1
                    errors.append(math.dist(centre(best), centre(obj)))
                    per_object[obj.label].append([b - t for b, t in zip(centre(best), centre(obj))])
                else:
                    print('%s: missed %s' % (self.camera, obj.label), file=sys.stderr)
            for d in free:
                print('%s: false positive at %.2f s: centre (%.3f %.3f %.3f), size (%.3f %.3f %.3f), %d points'
                      % ((self.camera, frame.header.stamp.to_sec() % 100) + centre(d) +
                         (d.dimensions.x, d.dimensions.y, d.dimensions.z, d.point_count)), file=sys.stderr)
        for label, offsets in sorted(per_object.items()):
            mean = [sum(o[k] for o in offsets) / len(offsets) for k in range(3)]
            print('%s: %-12s mean offset (%+.4f %+.4f %+.4f) m, %.4f m' % ((self.camera, label) + tuple(mean) +
                  (math.dist(mean, (0, 0, 0)),)), file=sys.stderr)
        recall = matched / visible
        precision = matched / detected if detected else 0.0
        error = sum(errors) / len(errors) if errors else float('inf')
        print('%s: recall %.3f (%d/%d), precision %.3f (%d/%d), mean centre error %.4f m'
              % (self.camera, recall, matched, visible, precision, matched, detected, error), file=sys.stderr)
        self.assertGreaterEqual(recall, 0.98)
        self.assertGreaterEqual(precision, 0.98)
        self.assertLessEqual(error, 0.01)

    def test_objects_come_at_the_bag_rate(self):
        """Every frame of the 2 Hz bag is processed once the ICP frames are over (wall clock, the
        bag plays in real time): as many frames a second on average, and no faster than the bag
        between most two frames (frames held up by a busy machine arrive in a burst after it)."""
        self.wait_for_frames()
        arrivals = self.arrivals[SKIP_FRAMES:]
        rate = (len(arrivals) - 1) / (arrivals[-1] - arrivals[0])
        typical_rate = 1.0 / statistics.median(b - a for a, b in zip(arrivals, arrivals[1:]))
        print('%s: %.2f object frames/s (median interval: %.2f/s)' % (self.camera, rate, typical_rate),
              file=sys.stderr)
        self.assertGreaterEqual(rate, BAG_RATE_HZ - 0.6)
        self.assertLessEqual(typical_rate, BAG_RATE_HZ + 0.6)

    def test_calibration_matches_true_pose(self):
        """The registered camera frame on tf against the true one: world <- camN_true_link <- optical."""
        buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(buffer)
        registered = '%s_rgb_optical_frame_registered' % self.camera
        deadline = time.time() + 90.0
        # The refined pose is final once the ICP frames are past (objects are published after them).
        while len(self.detections) < SKIP_FRAMES and time.time() < deadline and not rospy.is_shutdown():
            time.sleep(0.1)
        measured = buffer.lookup_transform('world', registered, rospy.Time(0), rospy.Duration(30.0))
        true_link = buffer.lookup_transform('world', '%s_true_link' % self.camera, rospy.Time(0), rospy.Duration(5.0))
        optical = buffer.lookup_transform('%s_link' % self.camera, '%s_rgb_optical_frame' % self.camera,
                                          rospy.Time(0), rospy.Duration(5.0))
        true = matrix(true_link.transform) @ matrix(optical.transform)
        difference = numpy.linalg.inv(true) @ matrix(measured.transform)
        translation = float(numpy.linalg.norm(difference[:3, 3]))
        angle = math.degrees(math.acos(max(-1.0, min(1.0, (difference[0, 0] + difference[1, 1] + difference[2, 2] - 1) / 2))))
        print('%s: calibration error %.1f mm, %.2f deg' % (self.camera, translation * 1000, angle), file=sys.stderr)
        self.assertLessEqual(translation, MAX_CALIBRATION_ERROR[0])
        self.assertLessEqual(angle, MAX_CALIBRATION_ERROR[1])


if __name__ == '__main__':
    rospy.init_node('camera_bag_rostest')
    rostest.rosrun('kitchen_perception', 'objects_match_ground_truth', ObjectsMatchGroundTruth)
