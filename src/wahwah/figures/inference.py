"""Figures of the inference stage."""
