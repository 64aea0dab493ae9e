# Event extraction of the action_recognition node (a2sn.events.EventExtractor), loaded by
# launch/action_recognition.launch (its confirm_frames and min_confidence args override) and read
# by `a2sn demonstrations` when no --params is given, so that recordings become events by the
# node's rules.
confirm_frames: 2  # consecutive frames that confirm an object present or moving
lost_s: 2.0  # unseen this long: no longer present
move_m: 0.05  # horizontal displacement that means moving
lift_m: 0.03  # vertical displacement that means moving
still_m: 0.02  # stays within this ...
still_s: 1.0  # ... this long: no longer moving
min_confidence: 0.0  # detections whose label confidence is below this are ignored
# Only objects inside the table volume count (world frame, kitchen_sim's worktop):
# [min_x, max_x, min_y, max_y, min_z, max_z]; shelves and the floor are outside.
region: [-1.0, 1.0, -0.4, 0.4, 0.85, 1.6]
# Objects become present only resting on the table top (world z, metres): the arm and
# hand over the table are not taken for objects. Unset support_z: no such check.
support_z: 0.90
support_m: 0.03
