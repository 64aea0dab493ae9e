# Output of the A2SN action recogniser at header.stamp.
std_msgs/Header header
# Names of the known actions; the arrays below are indexed like this one.
string[] actions
# Per action: the highest depth-corrected node value of its graph.
float64[] max_values
# Per action: (max_i - max_j) / max_j against the strongest other action j (thesis
# §12.3): +inf while every other action is at 0, 0 for a tie or when all are at 0.
float64[] relative_values
# The recognised action, or "" while no action passes the decision function.
string recognised
# Relative value of the recognised action (0 when none is recognised; +inf as above).
float64 confidence
# Time since the graph batch that produced this decision started.
duration elapsed
