"""JSON schemas (YAML) of the run config and of device files."""
