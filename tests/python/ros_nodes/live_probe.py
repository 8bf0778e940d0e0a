#!/usr/bin/env python3
"""A rospy node that drives `odolab ros` as a student's node drives the robot: in simulated time
(use_sim_time, set by odolab as by Gazebo) it publishes /cmd_vel for 2 s straight, then for 2 s
turning in place, then publishes `reset`, and prints what /sensor_state, /odom,
/ground_truth/odom and /clock said at each stage as one JSON line."""
import json
import sys

import rospy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from std_msgs.msg import Empty

sys.path.insert(0, sys.argv[1])
from turtlebot3_msgs.msg import SensorState  # noqa: E402

LINEAR = float(sys.argv[2])  # m/s
ANGULAR = float(sys.argv[3])  # rad/s
DURATION = 2.0  # simulated s per motion


class Probe:
    def __init__(self):
        self.state = self.odom = self.truth = None
        self.clocks = []
        rospy.Subscriber("sensor_state", SensorState, self.on_state)
        rospy.Subscriber("odom", Odometry, self.on_odom)
        rospy.Subscriber("ground_truth/odom", Odometry, self.on_truth)
        rospy.Subscriber("clock", Clock, lambda m: self.clocks.append(m.clock.to_sec()))
        self.cmd = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        self.reset = rospy.Publisher("reset", Empty, queue_size=1, latch=True)

    def on_state(self, m):
        self.state = m

    def on_odom(self, m):
        self.odom = m

    def on_truth(self, m):
        self.truth = m

    def snapshot(self):
        def pose(m):
            p, q = m.pose.pose.position, m.pose.pose.orientation
            return [p.x, p.y, q.z, q.w]

        return {"t": rospy.get_time(), "ticks": [self.state.left_encoder, self.state.right_encoder],
                "stamp": self.state.header.stamp.to_sec(), "odom": pose(self.odom),
                "truth": pose(self.truth), "clock": self.clocks[-1] if self.clocks else None}

    def drive(self, linear, angular):
        """Returns how long (simulated s) the command was on: from its first message to the zero."""
        rate = rospy.Rate(10)
        start = rospy.get_time()
        twist = Twist()
        twist.linear.x, twist.angular.z = linear, angular
        while rospy.get_time() - start < DURATION and not rospy.is_shutdown():
            self.cmd.publish(twist)
            rate.sleep()
        self.cmd.publish(Twist())  # exactly zero, as the lab's nodes stop
        on = rospy.get_time() - start
        rospy.sleep(1.0)  # come to rest
        return on

    def run(self):
        while (self.state is None or self.odom is None or self.truth is None) \
                and not rospy.is_shutdown():
            rospy.sleep(0.1)
        while self.cmd.get_num_connections() == 0 or self.reset.get_num_connections() == 0:
            rospy.sleep(0.1)
        stages = {"start": self.snapshot()}
        on = self.drive(LINEAR, 0.0)
        stages["straight"] = dict(self.snapshot(), on=on)
        on = self.drive(0.0, ANGULAR)
        stages["turn"] = dict(self.snapshot(), on=on)
        self.reset.publish(Empty())
        rospy.sleep(0.5)
        stages["reset"] = self.snapshot()
        stages["clock_monotonic"] = all(b >= a for a, b in zip(self.clocks, self.clocks[1:]))
        stages["use_sim_time"] = rospy.get_param("/use_sim_time")
        print(json.dumps(stages), flush=True)


if __name__ == "__main__":
    rospy.init_node("live_probe")
    Probe().run()
