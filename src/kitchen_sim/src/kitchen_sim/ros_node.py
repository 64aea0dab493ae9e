"""sim_node: the simulated kitchen published live like kinect2_bridge, plus tf and ground truth.

Parameters (private): ~seed, ~task, ~rate (Hz), ~cameras (count, 0 = all), ~clean, ~kitchen,
~camera_config, ~master_sequences (paths, '' = defaults), ~count (actions of a sequence),
~realtime (true: wall-clock pace and stamps; false: as fast as possible, publishing /clock,
run with /use_sim_time), ~loop (restart the task when it ends), ~prerender (N > 0: render N
frames spread over the task once, then publish them over and over at ~rate with fresh
stamps: a camera source at a rate the renderer cannot reach live, for benchmarks),
~dropout (fault injection: {camera: camN, from_s: T0, to_s: T1} silences that camera's
topics from T0 to T1 s of scene time, as if it had stopped).
Several hosts (scripts/multihost): ~publish_cameras (false: ground truth, tf and /clock only,
the clouds come from the camera hosts), ~camera (a camera name: render and publish only that
camera, as the host its Kinect is plugged into would, at each new /clock time of the node that
publishes the ground truth, skipping the times it had no time for; no ground truth or hand tf,
which need every view).
Per camera N: camN/sd/{points, image_depth, image_color_rect, camera_info}; images and clouds
are only built while someone subscribes. Ground truth: ~ground_truth/{objects, events, action};
/tf_static: world -> camN_link (the deliberately wrong calibration), camN_link ->
camN_rgb_optical_frame, world -> camN_true_link (the true pose); /tf: the hand.
"""
import threading

import rospy
from kitchen_msgs.msg import ActionLabel, EventArray, ObjectArray
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image, PointCloud2
from tf2_msgs.msg import TFMessage

from . import ros_msgs
from .config import DEFAULT_CAMERAS, DEFAULT_KITCHEN, ConfigError
from .faults import Dropout
from .simulator import Simulator

CAMERA_TOPICS = (('points', PointCloud2, ros_msgs.point_cloud), ('image_depth', Image, ros_msgs.depth_image),
                 ('image_color_rect', Image, ros_msgs.colour_image))


class SimNode:
    """Publishes the frames of a Simulator at a fixed rate of scene time."""

    def __init__(self, sim, rate, realtime, loop, prerender=0, dropout=None, only_camera=None, publish_cameras=True):
        self.sim, self.rate, self.realtime, self.loop, self.prerender = sim, rate, realtime, loop, prerender
        self.dropout, self.only_camera = dropout, only_camera
        self.cameras = [c for c in sim.cameras if publish_cameras and only_camera in (None, c.name)]
        self.camera_pubs = []
        for camera in self.cameras:
            topics = ros_msgs.camera_topics(camera)
            # A few frames of slack: a subscriber busy for one frame period loses none of them.
            pubs = {key: (rospy.Publisher(topics[key], kind, queue_size=5), build) for key, kind, build in CAMERA_TOPICS}
            self.camera_pubs.append((camera, pubs, rospy.Publisher(topics['camera_info'], CameraInfo, queue_size=2)))
        self.truth = only_camera is None
        if self.truth:
            self.objects = rospy.Publisher('~ground_truth/objects', ObjectArray, queue_size=5)
            self.events = rospy.Publisher('~ground_truth/events', EventArray, queue_size=5)
            self.action = rospy.Publisher('~ground_truth/action', ActionLabel, queue_size=5)
            self.tf = rospy.Publisher('/tf', TFMessage, queue_size=20)
        self.tf_static = rospy.Publisher('/tf_static', TFMessage, queue_size=1, latch=True)
        self.clock = None if realtime or only_camera else rospy.Publisher('/clock', Clock, queue_size=2)

    def spin(self):
        if self.prerender > 0:
            return self.spin_prerendered()
        if self.only_camera and not self.realtime:
            return self.spin_following_clock()
        base = rospy.Time.now() if self.realtime else ros_msgs.EPOCH
        self.tf_static.publish(ros_msgs.static_transforms(self.sim.cameras, base))
        period = 1.0 / self.rate
        length = max(self.sim.duration, period)
        wall_start = rospy.get_rostime() if self.realtime else None
        k = 0
        while not rospy.is_shutdown():
            elapsed = k * period
            lap, t = divmod(elapsed, length) if self.loop else (0, elapsed)
            if not self.loop and self.sim.duration and elapsed > self.sim.duration:
                rospy.loginfo('sim_node: task finished at %.1f s', elapsed)
                return
            lap_base = base + rospy.Duration.from_sec(lap * length)
            if self.clock:
                self.clock.publish(Clock(ros_msgs.stamp(elapsed, base)))
            self.publish(self.sim.frame(t, self.only_camera), t, lap_base)
            k += 1
            if self.realtime:
                delay = (wall_start + rospy.Duration.from_sec(k * period)) - rospy.get_rostime()
                if delay.to_sec() > 0:
                    rospy.sleep(delay)

    def spin_following_clock(self):
        """Renders this camera's frame at each new /clock time, the newest one when it falls behind."""
        self.tf_static.publish(ros_msgs.static_transforms(self.cameras, ros_msgs.EPOCH))
        moved = threading.Condition()
        clock = {'time': None}

        def on_clock(msg):
            with moved:
                clock['time'] = msg.clock
                moved.notify()

        rospy.Subscriber('/clock', Clock, on_clock, queue_size=1)
        done = None
        while not rospy.is_shutdown():
            with moved:
                moved.wait_for(lambda: clock['time'] not in (None, done) or rospy.is_shutdown(), timeout=1.0)
                now = clock['time']
            if now in (None, done):
                continue
            done, t = now, (now - ros_msgs.EPOCH).to_sec()
            if not self.loop and self.sim.duration and t > self.sim.duration:
                rospy.loginfo('sim_node: task finished at %.1f s', t)
                return
            self.publish(self.sim.frame(t % max(self.sim.duration, 1.0 / self.rate), self.only_camera), t,
                         ros_msgs.EPOCH)

    def spin_prerendered(self):
        """Publishes prerendered frames in a cycle, in wall-clock time, restamped to now."""
        times = [i * self.sim.duration / self.prerender for i in range(self.prerender)]
        frames = [self.messages(self.sim.frame(t), t, ros_msgs.EPOCH, lazy=False) for t in times]
        rospy.loginfo('sim_node: %d frames prerendered, publishing them at %g Hz', len(frames), self.rate)
        self.tf_static.publish(ros_msgs.static_transforms(self.sim.cameras, rospy.Time.now()))
        rate, k = rospy.Rate(self.rate), 0
        while not rospy.is_shutdown():
            now = rospy.Time.now()
            for pub, msg in frames[k % len(frames)]:
                for header in ([t.header for t in msg.transforms] if isinstance(msg, TFMessage) else [msg.header]):
                    header.stamp = now
                if pub.get_num_connections():
                    pub.publish(msg)
            k += 1
            rate.sleep()

    def messages(self, frame, t, base, lazy=True):
        """(publisher, message) pairs of one frame; lazy: clouds and images only for topics with subscribers."""
        out = []
        for camera, pubs, info in self.camera_pubs:
            if self.dropout and self.dropout.silences(camera.name, t):
                continue
            view = frame.views[camera.name]
            out.append((info, ros_msgs.camera_info(camera, t, base)))
            out.extend((pub, build(camera, view, t, base)) for pub, build in pubs.values()
                       if not lazy or pub.get_num_connections())
        if not self.truth:
            return out
        return out + [(self.objects, ros_msgs.ground_truth_objects(frame, base)),
                      (self.events, ros_msgs.ground_truth_events(frame, base)),
                      (self.action, ros_msgs.ground_truth_action(frame, base)),
                      (self.tf, ros_msgs.hand_transform(frame, base))]

    def publish(self, frame, t, base):
        for pub, msg in self.messages(frame, t, base):
            pub.publish(msg)


def main():
    rospy.init_node('kitchen_sim')
    param = lambda name, default: rospy.get_param('~' + name, default)
    try:
        sim = Simulator(param('seed', 0), param('task', 'coffee'), param('kitchen', '') or DEFAULT_KITCHEN,
                        param('camera_config', '') or DEFAULT_CAMERAS, param('master_sequences', '') or None,
                        clean=param('clean', False), camera_count=param('cameras', 0) or None,
                        sequence_count=param('count', 3),
                        objects=[n.strip() for n in str(param('objects', '')).split(',') if n.strip()] or None)
        dropout = param('dropout', None)
        dropout = Dropout(dropout, [c.name for c in sim.cameras]) if dropout else None
        only_camera = param('camera', '') or None
        if only_camera is not None and only_camera not in [c.name for c in sim.cameras]:
            raise ConfigError('~camera: no camera named %r in %s' % (only_camera, [c.name for c in sim.cameras]))
    except ConfigError as error:
        rospy.logfatal('sim_node: %s', error)
        return 1
    rate = float(param('rate', 5.0))
    rospy.loginfo('sim_node: %s seed %d, %.1f s, %d camera(s) at %g Hz', sim.task, sim.seed, sim.duration,
                  len(sim.cameras), rate)
    SimNode(sim, rate, param('realtime', True), param('loop', True), int(param('prerender', 0)), dropout,
            only_camera, bool(param('publish_cameras', True))).spin()
    return 0
