"""wahwah: DRAG and Wah-Wah control of frequency-crowded, weakly anharmonic transmons.

Conventions: time in ns, angular frequency in rad/ns (2*pi*GHz); config keys carry
their unit in their name (``f01_GHz``, ``tg_ns``).
"""

__version__ = "0.1.0"
