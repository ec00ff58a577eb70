"""What is run on the simulated device: stroboscopic trains, Ramsey/echo, virtual Z, idling, RB.

May import ``config``, ``physics`` and ``control``. Returns raw signals; fits live in ``analysis``.
"""
