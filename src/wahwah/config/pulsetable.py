"""The run config's pulse table (Table S3 rows): the identity of a row. Imports nothing else of wahwah."""


def table_key(row: dict) -> tuple:
    """Identity of a Table S3 row: (bias_point, tg_ns, target, envelope, theta)."""
    return (row["bias_point"], float(row["tg_ns"]), row["target"], row["envelope"], row["theta"])
