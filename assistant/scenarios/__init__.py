"""Scripted conversations: the transcript format (load, save) and replaying it through the dialogue."""
