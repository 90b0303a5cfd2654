"""Arbor on a live robot: ``arbor serve`` as a ROS 2 node over Zenoh.

:mod:`.wire` is rmw_zenoh's wire format (keys, attachment, liveliness tokens, type hashes);
:mod:`.node` is the node (the dialogue, the policy and the record behind it).
"""
