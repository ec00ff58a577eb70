"""Run configuration and device files: load, merge, validate (schemas). Imports nothing else of wahwah."""
