"""Arbor dialogue package."""
