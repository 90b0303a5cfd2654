"""Arbor assistant package."""
