"""The durable record: the SQLite session store, exports, ROS 2 bags and their message types, reports."""
