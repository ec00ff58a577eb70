"""How results are fitted and inverted: decay fits, RB models, process transfer matrices.

May import ``config``, ``physics``, ``control`` and ``experiments``.
"""
