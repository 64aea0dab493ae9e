"""Input health for rospy nodes (input_health) and the bad-input rostests' builders (testing)."""
