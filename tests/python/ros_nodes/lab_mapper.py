#!/usr/bin/env python3
"""An occupancy-grid node in the style of the ROB521 Lab III starter (l3_mapping.py): it looks up
base_link -> base_scan and odom -> base_link when it starts, centres a MAP_DIM map on the start
pose, and for each /scan looks up odom -> base_scan, traces each beam with skimage's `line`
(free cells lose BETA of log-odds, the NUM_PTS_OBSTACLE cells at the end gain ALPHA), and
publishes the map on /map (nav_msgs/OccupancyGrid, probabilities 0..100) with tf map -> odom the
identity. Each beam is placed where base_scan was when it fired (the pose interpolated between
the first beam's and the last's). Prints "ready", then runs until shut down."""
import sys

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import LaserScan
from skimage.draw import line

MAP_DIM = (8.0, 8.0)  # m
CELL_SIZE = float(sys.argv[1]) if len(sys.argv) > 1 else 0.05  # m
NUM_PTS_OBSTACLE = 2
ALPHA = 1.0
BETA = 1.0


def yaw_of(q):
    return np.arctan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


class OccupancyGridMap:
    def __init__(self):
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.tf_broadcaster = tf2_ros.TransformBroadcaster()
        self.tf_buffer.lookup_transform("base_link", "base_scan", rospy.Time(0),
                                        rospy.Duration(20.0))
        start = self.tf_buffer.lookup_transform("odom", "base_link", rospy.Time(0),
                                                rospy.Duration(20.0)).transform.translation
        size = (int(MAP_DIM[0] / CELL_SIZE), int(MAP_DIM[1] / CELL_SIZE))
        self.map_msg = OccupancyGrid()
        self.map_msg.header.frame_id = "map"
        self.map_msg.info.resolution = CELL_SIZE
        self.map_msg.info.width, self.map_msg.info.height = size
        self.map_msg.info.origin.position.x = start.x - MAP_DIM[0] / 2
        self.map_msg.info.origin.position.y = start.y - MAP_DIM[1] / 2
        self.map_msg.info.origin.orientation.w = 1.0
        self.log_odds = np.zeros((size[1], size[0]))  # row = y, column = x
        self.map_pub = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        self.scans = 0
        rospy.Subscriber("scan", LaserScan, self.scan_cb, queue_size=1000)
        rospy.Timer(rospy.Duration(0.1), self.publish_map_tf)

    def publish_map_tf(self, _event):
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id, t.child_frame_id = "map", "odom"
        t.transform.rotation.w = 1.0
        self.tf_broadcaster.sendTransform(t)

    def lidar_pose(self, stamp):
        t = self.tf_buffer.lookup_transform("odom", "base_scan", stamp,
                                            rospy.Duration(2.0)).transform
        return np.array([t.translation.x, t.translation.y, yaw_of(t.rotation)])

    def scan_cb(self, scan):
        # The LiDAR turns while the robot moves: base_scan where the first beam fired and where
        # the last did, each beam at its share of the way between.
        first = self.lidar_pose(scan.header.stamp)
        last = self.lidar_pose(scan.header.stamp +
                               rospy.Duration(scan.time_increment * (len(scan.ranges) - 1)))
        last[2] = first[2] + np.arctan2(np.sin(last[2] - first[2]), np.cos(last[2] - first[2]))
        origin = self.map_msg.info.origin.position
        ranges = np.asarray(scan.ranges)
        share = np.linspace(0.0, 1.0, len(ranges))
        poses = first + share[:, None] * (last - first)
        angles = scan.angle_min + scan.angle_increment * np.arange(len(ranges))
        for r, a, (x, y, theta) in zip(ranges, angles, poses):
            if not np.isfinite(r) or r < scan.range_min or r > scan.range_max:
                continue
            x0 = int((x - origin.x) / CELL_SIZE)
            y0 = int((y - origin.y) / CELL_SIZE)
            ex = int((x + r * np.cos(theta + a) - origin.x) / CELL_SIZE)
            ey = int((y + r * np.sin(theta + a) - origin.y) / CELL_SIZE)
            if not (0 <= ex < self.log_odds.shape[1] and 0 <= ey < self.log_odds.shape[0]):
                continue  # a hit off the map
            rr, cc = line(y0, x0, ey, ex)
            free = max(len(rr) - NUM_PTS_OBSTACLE, 0)
            self.log_odds[rr[:free], cc[:free]] -= BETA
            self.log_odds[rr[free:], cc[free:]] += ALPHA
        p = 1 - 1 / (1 + np.exp(np.clip(self.log_odds, -50, 50)))
        data = np.rint(100 * p).astype(np.int8)
        self.map_msg.header.stamp = scan.header.stamp
        self.map_msg.data = data.flatten().tolist()
        self.map_pub.publish(self.map_msg)
        self.scans += 1


if __name__ == "__main__":
    rospy.init_node("occupancy_grid_mapper")
    mapper = OccupancyGridMap()
    print("ready", flush=True)
    rospy.spin()
    print(f"mapped {mapper.scans} scans", flush=True)
