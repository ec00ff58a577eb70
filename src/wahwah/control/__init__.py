"""Control: gate calibration, the gate set, leakage landscapes and the Wah-Wah optimiser.

May import ``config`` and ``physics``.
"""
