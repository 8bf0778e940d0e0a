#!/usr/bin/env python3
"""A wheel-radius node in the style of the ROB521 Lab III starter code
(l3_estimate_wheel_radius.py): it integrates the encoder ticks of /sensor_state while /cmd_vel
commands a non-zero linear speed and, when /cmd_vel returns to exactly zero, computes
r = 2 x / (dphi_r + dphi_l) with x = DRIVEN_DISTANCE. Prints "radius R" and exits."""
import sys

import numpy as np
import rospy
from geometry_msgs.msg import Twist

# turtlebot3_msgs is not in Debian: the message class from the definition odolab ships, as a
# student's catkin workspace would build it (genpy).
sys.path.insert(0, sys.argv[1])
from turtlebot3_msgs.msg import SensorState  # noqa: E402

DRIVEN_DISTANCE = float(sys.argv[2])  # m
TICKS_PER_ROTATION = 4096


class WheelRadiusEstimator:
    def __init__(self):
        self.recording = False
        self.last = None
        self.sum_rad = 0.0
        rospy.Subscriber("sensor_state", SensorState, self.sensor_callback)
        rospy.Subscriber("cmd_vel", Twist, self.cmd_callback)

    def sensor_callback(self, msg):
        ticks = np.array([msg.left_encoder, msg.right_encoder], dtype=np.int64)
        if self.recording and self.last is not None:
            step = (ticks - self.last + 2**31) % 2**32 - 2**31  # int32 wrap-around
            self.sum_rad += float(step.sum()) * 2 * np.pi / TICKS_PER_ROTATION
        self.last = ticks

    def cmd_callback(self, msg):
        if msg.linear.x != 0.0 and not self.recording:
            self.recording = True
        elif msg.linear.x == 0.0 and self.recording:
            self.recording = False
            print(f"radius {2 * DRIVEN_DISTANCE / self.sum_rad:.6f}", flush=True)
            rospy.signal_shutdown("done")


if __name__ == "__main__":
    rospy.init_node("wheel_radius_estimator")
    WheelRadiusEstimator()
    print("ready", flush=True)
    rospy.spin()
