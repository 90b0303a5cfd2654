"""Arbor policy package."""
