"""Scorecard rows of every stage and device summaries. May import every layer but ``figures``."""
